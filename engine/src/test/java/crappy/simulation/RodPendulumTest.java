package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.DistanceJointDef;
import crappy.dynamics.Integrator;
import crappy.geometry.CircleShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * A bob on a rigid rod (a distance joint, L = 1 m, anchors at the pivot and the bob's centre, so
 * the rod exerts no torque on the bob and it is a point pendulum) released from rest at θ0. The
 * exact period is T = 4·√(L/g)·K(sin(θ0/2)) with K the complete elliptic integral of the first
 * kind, here by the arithmetic-geometric mean (exact to rounding). Measured from the first to the
 * last upward crossing of the vertical over 100 periods, it must match within 0.1 %; the energy
 * above the lowest point, E = ½·m·v² + m·g·(y + L), must stay within 0.5 % of its start m·g·L·(1 − cos θ0)
 * throughout. Iterations of 1 ms: the joint is solved each iteration, so its error is that of the
 * iteration (ω·h ≈ 3e-3), far below both tolerances; 170° is the hardest, since near the top the
 * period depends steeply on the energy (dT/T ≈ 8·dE/E there).
 */
class RodPendulumTest {
    private static final double L = 1.0;
    private static final double G = 9.81;
    private static final int PERIODS = 100;
    private static final WorldConfig CONFIG = new WorldConfig(new Vec2(0.0, -G), 0.01, 10, 1,
            Integrator.SEMI_IMPLICIT_EULER);

    @ParameterizedTest(name = "released at {0} degrees")
    @ValueSource(doubles = {10.0, 90.0, 170.0})
    void periodMatchesTheEllipticIntegralWithin0point1PercentOver100Periods(double degrees) {
        double theta0 = Math.toRadians(degrees);
        World world = new World(CONFIG);
        Body pivot = world.addBody(BodyDef.staticBody(CircleShape.of(0.05)));
        Body bob = world.addBody(BodyDef.dynamic(CircleShape.of(0.1)).withTags(1, 0)
                .withPosition(L * DMath.sin(theta0), -L * DMath.cos(theta0)));
        world.addJoint(DistanceJointDef.rod(pivot, Vec2.ZERO, bob, Vec2.ZERO));
        double m = bob.mass();
        double e0 = m * G * L * (1.0 - DMath.cos(theta0));
        double expected = 4.0 * Math.sqrt(L / G) * ellipticK(DMath.sin(theta0 / 2.0));
        double previous = bob.positionX();
        double first = Double.NaN;
        double last = Double.NaN;
        int crossings = 0;
        double worstDrift = 0.0;
        while (crossings <= PERIODS) {
            world.update();
            double x = bob.positionX();
            Vec2 v = bob.velocity();
            double e = 0.5 * m * v.lengthSquared() + m * G * (bob.positionY() + L);
            worstDrift = Math.max(worstDrift, Math.abs(e - e0) / e0);
            if (previous < 0.0 && x >= 0.0) {
                double t = world.time() - CONFIG.deltaT() * x / (x - previous);
                if (crossings == 0) {
                    first = t;
                }
                last = t;
                crossings++;
            }
            previous = x;
        }
        double measured = (last - first) / PERIODS;
        System.out.printf("rod pendulum at %.0f deg: period %.7f s, exact %.7f s (error %.2e), energy drift %.2e%n",
                degrees, measured, expected, (measured - expected) / expected, worstDrift);
        assertEquals(expected, measured, 1e-3 * expected, "period");
        assertTrue(worstDrift <= 5e-3, "energy drift " + worstDrift);
    }

    /** K(k) = π / (2·AGM(1, √(1 − k²))). */
    static double ellipticK(double k) {
        double a = 1.0;
        double b = Math.sqrt(1.0 - k * k);
        for (int i = 0; i < 40 && a != b; i++) {
            double mean = 0.5 * (a + b);
            b = Math.sqrt(a * b);
            a = mean;
        }
        return Math.PI / (2.0 * a);
    }
}
