package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.Integrator;
import crappy.geometry.CircleShape;
import crappy.math.DMath;
import crappy.world.World;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * How each integrator treats an undamped linear oscillator's energy per sub-step, against the
 * exact amplification of its update matrix. With z = h·ω, in coordinates (x, v/ω) every method's
 * update is a·I + b·J (J a quarter turn), so it scales |(x, v/ω)|², the energy, by exactly
 * a² + b² for every state:
 * <ul>
 *   <li>improved Euler (Heun): a = 1 - z²/2, b = z, so a² + b² = 1 + z⁴/4 (grows);</li>
 *   <li>RK4: a = 1 - z²/2 + z⁴/24, b = z - z³/6 (shrinks for z below 2.8).</li>
 * </ul>
 * Semi-implicit Euler is not of that form: it conserves H = E ∓ (h·ω²/2)·m·x·v exactly (a slightly
 * tilted ellipse), and since ω·|x·v| ≤ E/m the tilt term is at most (z/2)·E, so the energy stays
 * between E0/(1 + z/2) and E0/(1 - z/2) forever instead of drifting. After 100 sub-steps at
 * z = 0.2 the measured energy must equal E0·(a² + b²)^100 to 1e-9 relative (rounding is ~1e-13).
 */
class IntegratorStabilityTest {
    private static final double OMEGA = 2 * DMath.PI;
    private static final double Z = 0.2;
    private static final double NATURAL = 2.0;
    private static final double AMPLITUDE = 0.5;
    private static final int STEPS = 100;

    private static double energyRatio(Integrator integrator) {
        double mass = 1.0;
        double k = OMEGA * OMEGA * mass;
        World world = new World(Scenes.coarse(integrator, Z / OMEGA, 0.0, 0.0));
        Body anchor = world.addBody(BodyDef.staticBody(CircleShape.of(0.1)));
        Body bob = world.addBody(BodyDef.dynamic(Scenes.discOfMass(mass)).withPosition(NATURAL + AMPLITUDE, 0.0));
        world.addConnector(ConnectorDef.between(anchor, bob, k).withNaturalLength(NATURAL));
        double e0 = 0.5 * k * AMPLITUDE * AMPLITUDE;
        for (int i = 0; i < STEPS; i++) {
            world.update();
        }
        double stretch = bob.positionX() - NATURAL;
        double energy = 0.5 * mass * bob.velocityX() * bob.velocityX() + 0.5 * k * stretch * stretch;
        return energy / e0;
    }

    @ParameterizedTest
    @CsvSource({"IMPROVED_EULER", "RK4"})
    void energyScalesByTheMethodsExactAmplificationPerStep(Integrator integrator) {
        double a;
        double b;
        if (integrator == Integrator.IMPROVED_EULER) {
            a = 1 - Z * Z / 2;
            b = Z;
        } else {
            a = 1 - Z * Z / 2 + Z * Z * Z * Z / 24;
            b = Z - Z * Z * Z / 6;
        }
        double perStep = a * a + b * b;
        double expected = DMath.pow(perStep, STEPS);
        double measured = energyRatio(integrator);
        System.out.printf("%s: energy ×%.12f after %d steps at ωh=%.1f, predicted ×%.12f (per step %.3e)%n",
                integrator, measured, STEPS, Z, expected, perStep - 1);
        assertEquals(expected, measured, 1e-9 * expected);
    }

    @ParameterizedTest
    @CsvSource({"SEMI_IMPLICIT_EULER"})
    void symplecticEulerKeepsEnergyWithinItsBoundedWobble(Integrator integrator) {
        double measured = energyRatio(integrator);
        System.out.printf("%s: energy ×%.6f after %d steps at ωh=%.1f%n", integrator, measured, STEPS, Z);
        assertTrue(measured >= 1 / (1 + Z / 2) - 1e-12 && measured <= 1 / (1 - Z / 2) + 1e-12,
                "energy ratio " + measured + " outside the bound of the conserved form");
    }
}
