package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;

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
 * A pendulum: a bob on a stiff connector (k = 1e5 N/m, 1 kg) from a static pivot, released at
 * θ0 = 0.05 rad, default configuration. Expected period 2π√(L/g) with L the connector's length
 * under the bob's weight, L0 + m·g/k (a 1e-4 relative correction), times the finite-amplitude
 * factor 1 + θ0²/16 (1.6e-4). Within 1% (the requirement); the stiff radial mode (ω·h = 0.03) is
 * well inside every integrator's stability limit, and crossing interpolation error is below 1e-5.
 */
class PendulumTest {
    private static final double MASS = 1.0;
    private static final double K = 1e5;
    private static final double L0 = 1.0;
    private static final double G = 9.81;
    private static final double THETA0 = 0.05;

    @ParameterizedTest
    @EnumSource(Integrator.class)
    void smallAnglePeriodIsTwoPiRootLOverG(Integrator integrator) {
        WorldConfig config = WorldConfig.DEFAULT.withIntegrator(integrator);
        World world = new World(config);
        Body pivot = world.addBody(BodyDef.staticBody(CircleShape.of(0.05)));
        double length = L0 + MASS * G / K;
        Body bob = world.addBody(BodyDef.dynamic(Scenes.discOfMass(MASS))
                .withPosition(length * DMath.sin(THETA0), -length * DMath.cos(THETA0)));
        world.addConnector(ConnectorDef.between(pivot, bob, K).withNaturalLength(L0));
        double previous = bob.positionX();
        double first = Double.NaN;
        double last = Double.NaN;
        int crossings = 0;
        int updates = (int) Math.round(12.0 / config.deltaT());
        for (int i = 0; i < updates; i++) {
            world.update();
            double x = bob.positionX();
            if (previous < 0.0 && x >= 0.0) {
                double t = world.time() - config.deltaT() * x / (x - previous);
                if (crossings == 0) {
                    first = t;
                }
                last = t;
                crossings++;
            }
            previous = x;
        }
        double measured = (last - first) / (crossings - 1);
        double expected = 2 * DMath.PI * Math.sqrt(length / G) * (1 + THETA0 * THETA0 / 16);
        System.out.printf("%s pendulum: period %.6f s over %d periods, expected %.6f (error %.2e)%n", integrator,
                measured, crossings - 1, expected, (measured - expected) / expected);
        assertEquals(expected, measured, 0.01 * expected);
    }
}
