package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.Integrator;
import crappy.dynamics.Truncation;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/**
 * A rod hung by one end from a static pivot swings as a compound pendulum: period
 * 2π√(I_pivot / (m·g·d)), with d the distance from the anchor to the centre of mass and
 * I_pivot = I_cm + m·d². This exercises off-centre anchors, torque and rotation together over many
 * sub-steps. The hinge is a stiff zero-length connector (k = 1e6 N/m): a zero-length spring's force
 * is exactly -k·r, smooth through r = 0, and its sag m·g/k = 1e-5 m changes d by 2e-5 relative.
 * Released at θ0 = 0.05 rad, so the finite-amplitude factor 1 + θ0²/16 applies (1.6e-4). Within 1%,
 * the same bound as the simple pendulum.
 *
 * <p>Improved Euler is left out on purpose: the hinge's stiff sideways mode (ω ≈ 2000 rad/s,
 * ω·h = 0.2) is undamped, and Heun's method amplifies an undamped oscillation's energy by
 * 1 + (ω·h)⁴/4 per sub-step ({@link IntegratorStabilityTest}), about e^40 over these 10 s. That is
 * the method, not a defect to hide; the documentation says to use semi-implicit Euler or RK4 for
 * stiff undamped connectors.
 */
class CompoundPendulumTest {
    private static final double HALF_WIDTH = 0.05;
    private static final double HALF_LENGTH = 0.5;
    private static final double DENSITY = 10.0;
    private static final double K = 1e6;
    private static final double G = 9.81;
    private static final double THETA0 = 0.05;

    @ParameterizedTest
    @EnumSource(value = Integrator.class, names = {"SEMI_IMPLICIT_EULER", "RK4"})
    void rodHungByItsEndSwingsWithTheCompoundPendulumPeriod(Integrator integrator) {
        WorldConfig config = WorldConfig.DEFAULT.withIntegrator(integrator);
        World world = new World(config);
        Body pivot = world.addBody(BodyDef.staticBody(CircleShape.of(0.01)));
        double d = HALF_LENGTH;
        Body rod = world.addBody(BodyDef.dynamic(PolygonShape.box(HALF_WIDTH, HALF_LENGTH)).withDensity(DENSITY)
                .withAngle(THETA0).withPosition(d * DMath.sin(THETA0), -d * DMath.cos(THETA0)));
        world.addConnector(new ConnectorDef(pivot, Vec2.ZERO, rod, new Vec2(0, HALF_LENGTH), 0.0, K, 0.0,
                Truncation.none(), false));
        double previous = rod.angle();
        double first = Double.NaN;
        double last = Double.NaN;
        int crossings = 0;
        int updates = (int) Math.round(10.0 / config.deltaT());
        for (int i = 0; i < updates; i++) {
            world.update();
            double a = rod.angle();
            if (previous > 0.0 && a <= 0.0) {
                double t = world.time() - config.deltaT() * a / (a - previous);
                if (crossings == 0) {
                    first = t;
                }
                last = t;
                crossings++;
            }
            previous = a;
        }
        double m = rod.mass();
        double iPivot = rod.inertia() + m * d * d;
        double expected = 2 * DMath.PI * Math.sqrt(iPivot / (m * G * d)) * (1 + THETA0 * THETA0 / 16);
        double measured = (last - first) / (crossings - 1);
        System.out.printf("%s compound pendulum: period %.6f s over %d periods, expected %.6f (error %.2e)%n",
                integrator, measured, crossings - 1, expected, (measured - expected) / expected);
        assertEquals(expected, measured, 0.01 * expected);
    }
}
