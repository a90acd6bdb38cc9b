package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.Integrator;
import crappy.dynamics.RevoluteJointDef;
import crappy.geometry.PolygonShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import org.junit.jupiter.api.Test;

/**
 * Two uniform rods (length L, mass m, inertia m·L²/12 about the centre, set by the inertia
 * override so the rods' thickness does not enter) hang in a chain from hinges: the first from a
 * static pivot, the second from the first's lower end. For small angles the equations of motion are
 * M·θ'' + K·θ = 0 with M = m·L²·[[4/3, 1/2], [1/2, 1/3]] and K = m·g·L·[[3/2, 0], [0, 1/2]], whose
 * lowest mode has ω² = (g/L)·(3 − 6/√7) and shape θ2 = ((3 − 8s/3)/s)·θ1 with s = ω²·L/g. Started
 * from rest in that shape at θ1 = 0.01 rad (amplitude corrections of order θ²/16 ≈ 6e-6), the first
 * rod must swing at that frequency within 0.1 %.
 */
class HingeChainTest {
    private static final double L = 1.0;
    private static final double G = 9.81;
    private static final double MASS = 2.0;

    @Test
    void compoundDoublePendulumSwingsInItsLowestModeAtTheClosedFormFrequency() {
        double s = 3.0 - 6.0 / Math.sqrt(7.0);
        double theta1 = 0.01;
        double theta2 = (3.0 - 8.0 * s / 3.0) / s * theta1;
        WorldConfig config = new WorldConfig(new Vec2(0.0, -G), 0.01, 10, 1, Integrator.SEMI_IMPLICIT_EULER);
        World world = new World(config);
        Body pivot = world.addBody(BodyDef.staticBody(PolygonShape.box(0.05, 0.05)).withTags(0, 0));
        // rods hang along their local −y from their top end, which is each rod's origin
        Vec2 top2 = new Vec2(L * DMath.sin(theta1), -L * DMath.cos(theta1));
        Body rod1 = world.addBody(rod().withAngle(theta1));
        Body rod2 = world.addBody(rod().withPosition(top2.x(), top2.y()).withAngle(theta2));
        world.addJoint(RevoluteJointDef.hinge(pivot, rod1, Vec2.ZERO));
        world.addJoint(RevoluteJointDef.hinge(rod1, rod2, top2));
        double period = 2.0 * Math.PI / Math.sqrt(s * G / L);
        double previous = rod1.angle();
        double first = Double.NaN;
        double last = Double.NaN;
        int crossings = 0;
        while (crossings <= 20) {
            world.update();
            double a = rod1.angle();
            if (previous < 0.0 && a >= 0.0) {
                double t = world.time() - config.deltaT() * a / (a - previous);
                if (crossings == 0) {
                    first = t;
                }
                last = t;
                crossings++;
            }
            previous = a;
        }
        double measured = (last - first) / 20;
        System.out.printf("hinge chain: lowest mode period %.7f s, closed form %.7f s (error %.2e)%n", measured, period,
                (measured - period) / period);
        assertEquals(period, measured, 1e-3 * period);
    }

    private static BodyDef rod() {
        PolygonShape shape = PolygonShape.of(java.util.List.of(new Vec2(-0.02, -L), new Vec2(0.02, -L),
                new Vec2(0.02, 0.0), new Vec2(-0.02, 0.0)));
        return BodyDef.dynamic(shape).withTags(0, 0).withMass(MASS, MASS * L * L / 12.0);
    }
}
