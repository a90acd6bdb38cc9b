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
import crappy.world.WorldConfig;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/**
 * A mass hanging from a static anchor on a connector, under gravity, at the default configuration
 * (20 ms updates, 100 iterations, 2 sub-steps, so h = 1e-4 s). Gravity shifts the equilibrium by
 * m·g/k but leaves the period 2π√(m/k).
 *
 * <p>Tolerances. Period within 0.5% (the requirement); the integrators' own period error at
 * ω·h = 6.3e-4 is below 1e-7 and crossing-time interpolation adds under 1e-5, so a miss means a
 * wrong force, not noise. Energy drift under 1% of the oscillation energy ½·k·A² over 100
 * periods (the requirement); semi-implicit Euler's bounded energy wobble is about ω·h/2 ≈ 3e-4.
 */
class SpringMassTest {
    private static final double MASS = 1.0;
    private static final double PERIOD = 1.0;
    private static final double K = 4 * DMath.PI * DMath.PI * MASS / (PERIOD * PERIOD);
    private static final double NATURAL = 2.0;
    private static final double AMPLITUDE = 0.5;
    private static final double G = 9.81;

    record Run(double measuredPeriod, double maxEnergyDrift) {
    }

    static Run hang(WorldConfig config, int periods) {
        World world = new World(config);
        Body anchor = world.addBody(BodyDef.staticBody(CircleShape.of(0.1)));
        double equilibrium = -(NATURAL + MASS * G / K);
        Body bob = world.addBody(BodyDef.dynamic(Scenes.discOfMass(MASS)).withPosition(0.0, equilibrium - AMPLITUDE));
        world.addConnector(ConnectorDef.between(anchor, bob, K).withNaturalLength(NATURAL));
        double oscillationEnergy = 0.5 * K * AMPLITUDE * AMPLITUDE;
        double e0 = Double.NaN;
        double maxDrift = 0.0;
        double previous = -AMPLITUDE;
        double firstCrossing = Double.NaN;
        double lastCrossing = Double.NaN;
        int crossings = 0;
        int updates = (int) Math.round(periods * PERIOD / config.deltaT());
        for (int i = 0; i < updates; i++) {
            world.update();
            double y = bob.positionY();
            double vy = bob.velocityY();
            double stretch = -y - NATURAL;
            double energy = 0.5 * MASS * (vy * vy + bob.velocityX() * bob.velocityX()) + 0.5 * K * stretch * stretch
                    + MASS * G * y;
            if (Double.isNaN(e0)) {
                e0 = energy;
            }
            maxDrift = Math.max(maxDrift, Math.abs(energy - e0) / oscillationEnergy);
            double displacement = y - equilibrium;
            if (previous < 0.0 && displacement >= 0.0) {
                double t = world.time() - config.deltaT() * displacement / (displacement - previous);
                if (crossings == 0) {
                    firstCrossing = t;
                }
                lastCrossing = t;
                crossings++;
            }
            previous = displacement;
        }
        return new Run((lastCrossing - firstCrossing) / (crossings - 1), maxDrift);
    }

    @ParameterizedTest
    @EnumSource(Integrator.class)
    void periodIsTwoPiRootMOverKAndEnergyHoldsOverOneHundredPeriods(Integrator integrator) {
        Run run = hang(WorldConfig.DEFAULT.withIntegrator(integrator), 100);
        double periodError = (run.measuredPeriod() - PERIOD) / PERIOD;
        System.out.printf("%s spring-mass: period %.7f s (error %.2e), max energy drift %.2e of ½kA²%n", integrator,
                run.measuredPeriod(), periodError, run.maxEnergyDrift());
        assertEquals(0.0, periodError, 0.005, "period within 0.5% of 2π√(m/k)");
        assertTrue(run.maxEnergyDrift() < 0.01, "energy drift " + run.maxEnergyDrift() + " over 100 periods");
    }
}
