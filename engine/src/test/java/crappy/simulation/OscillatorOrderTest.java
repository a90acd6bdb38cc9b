package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;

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
 * Convergence order of each integrator where the force depends on position (a connector
 * oscillator, ω = 2π, no gravity): the largest position error over one period against
 * A·cos(ωt) is measured at h and h/2 (one sub-step per update), and the observed order
 * log2(e(h)/e(h/2)) must be within 0.15 of the method's order (1, 2, 4). Steps of 1/100 and 1/200
 * of a period are in the asymptotic range (ω·h ≤ 0.063) and far above rounding (errors ≥ 1e-9).
 */
class OscillatorOrderTest {
    private static final double K = 4 * DMath.PI * DMath.PI;
    private static final double NATURAL = 2.0;
    private static final double AMPLITUDE = 0.5;

    private static double maxError(Integrator integrator, double h) {
        World world = new World(Scenes.coarse(integrator, h, 0.0, 0.0));
        Body anchor = world.addBody(BodyDef.staticBody(CircleShape.of(0.1)));
        Body bob = world.addBody(BodyDef.dynamic(Scenes.discOfMass(1.0)).withPosition(NATURAL + AMPLITUDE, 0.0));
        world.addConnector(ConnectorDef.between(anchor, bob, K).withNaturalLength(NATURAL));
        double worst = 0.0;
        int updates = (int) Math.round(1.0 / h);
        for (int i = 0; i < updates; i++) {
            world.update();
            double exact = NATURAL + AMPLITUDE * DMath.cos(2 * DMath.PI * world.time());
            worst = Math.max(worst, Math.abs(bob.positionX() - exact));
        }
        return worst;
    }

    @ParameterizedTest
    @CsvSource({"SEMI_IMPLICIT_EULER, 1", "IMPROVED_EULER, 2", "RK4, 4"})
    void halvingTheStepDividesTheErrorByTwoToTheOrder(Integrator integrator, int order) {
        double coarse = maxError(integrator, 0.01);
        double fine = maxError(integrator, 0.005);
        double observed = DMath.log(coarse / fine) / DMath.log(2.0);
        System.out.printf("%s oscillator: error %.3e at h=0.01, %.3e at h=0.005, observed order %.3f%n", integrator,
                coarse, fine, observed);
        assertEquals(order, observed, 0.15);
    }
}
