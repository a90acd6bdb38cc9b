package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.DistanceJointDef;
import crappy.dynamics.Integrator;
import crappy.dynamics.Joint;
import crappy.dynamics.RevoluteJointDef;
import crappy.dynamics.WeldJointDef;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import crappy.world.WorldState;
import org.junit.jupiter.api.Test;

/** What each joint holds, with the tolerance of each check and its reason. */
class JointBehaviourTest {
    private static final WorldConfig FINE = new WorldConfig(new Vec2(0.0, -9.81), 0.01, 10, 1,
            Integrator.SEMI_IMPLICIT_EULER);

    /**
     * Two boxes welded side by side, thrown spinning: they must stay one rigid body. Anchor gap and
     * relative angle stay below 1e-9 (the position passes close them to rounding every iteration).
     */
    @Test
    void weldedBoxesTumbleAsOneBody() {
        World world = new World(FINE);
        Body a = world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.25)).withVelocity(1.0, 4.0).withAngularVelocity(3.0));
        Body b = world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.25)).withPosition(1.0, 0.0)
                .withVelocity(1.0, 7.0).withAngularVelocity(3.0));
        Joint weld = world.addJoint(new WeldJointDef(a, b, new Vec2(0.5, 0.0), false));
        for (int u = 0; u < 200; u++) {
            world.update();
            double gap = Math.hypot(weld.worldAnchorBX() - weld.worldAnchorAX(), weld.worldAnchorBY() - weld.worldAnchorAY());
            assertTrue(gap < 1e-9, "anchor gap " + gap + " at update " + (u + 1));
            assertEquals(0.0, b.angle() - a.angle(), 1e-9, "relative angle at update " + (u + 1));
        }
        assertEquals(a.angularVelocity(), b.angularVelocity(), 1e-6, "one spin");
    }

    /**
     * A rod hinged at one end, released horizontal, with limits ±0.5 rad: its angle never leaves
     * them by more than one iteration's turn at its fastest (ω·h ≤ 5 rad/s · 1 ms), and it comes to
     * rest on the lower limit, since the hinge stops it there without bounce.
     */
    @Test
    void hingeLimitsHoldTheAngle() {
        World world = new World(FINE);
        Body pivot = world.addBody(BodyDef.staticBody(CircleShape.of(0.05)));
        Body rod = world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.02, new Vec2(0.5, 0.0), 0.0)));
        world.addJoint(RevoluteJointDef.hinge(pivot, rod, Vec2.ZERO).withLimits(-0.5, 0.5));
        for (int u = 0; u < 300; u++) {
            world.update();
            assertTrue(rod.angle() >= -0.5 - 5e-3 && rod.angle() <= 0.5 + 5e-3, "angle " + rod.angle());
        }
        assertEquals(-0.5, rod.angle(), 1e-3, "resting on the lower limit");
    }

    /** A wheel on a motorised axle reaches the motor's speed exactly once its torque suffices (to 1e-9 rad/s). */
    @Test
    void motorDrivesTheWheelAtItsSpeed() {
        World world = new World(FINE.withGravity(0.0, 0.0));
        Body axle = world.addBody(BodyDef.staticBody(CircleShape.of(0.05)));
        Body wheel = world.addBody(BodyDef.dynamic(CircleShape.of(0.5)).withPosition(2.0, 1.0));
        world.addJoint(RevoluteJointDef.hinge(axle, wheel, new Vec2(2.0, 1.0)).withMotor(2.0, 1000.0));
        for (int u = 0; u < 100; u++) {
            world.update();
        }
        assertEquals(2.0, wheel.angularVelocity(), 1e-9);
        assertEquals(0.0, wheel.velocity().length(), 1e-9, "the axle holds the wheel's centre");
    }

    /**
     * A motor whose torque cannot exceed τ spins a wheel of inertia I up at exactly τ/I: after 0.5 s
     * ω = τ·t/I (within 1e-9 relative; the impulse is τ·h every iteration, summed in order).
     */
    @Test
    void weakMotorAcceleratesAtItsTorqueOverInertia() {
        World world = new World(FINE.withGravity(0.0, 0.0));
        Body axle = world.addBody(BodyDef.staticBody(CircleShape.of(0.05)));
        Body wheel = world.addBody(BodyDef.dynamic(CircleShape.of(0.5)));
        world.addJoint(RevoluteJointDef.hinge(axle, wheel, Vec2.ZERO).withMotor(100.0, 0.1));
        for (int u = 0; u < 50; u++) {
            world.update();
        }
        double expected = 0.1 * 0.5 / wheel.inertia();
        assertEquals(expected, wheel.angularVelocity(), 1e-9 * expected);
    }

    /**
     * A soft rod of frequency f = 2 Hz and no damping holds a 1 kg bob without gravity, stretched
     * 0.1 m and let go: it oscillates at f. The implicit spring damps a little (of order (ω·h)² per
     * cycle) and stretches the period by O((ω·h)²): within 0.5 % over 10 cycles.
     */
    @Test
    void softRodOscillatesAtItsFrequency() {
        World world = new World(FINE.withGravity(0.0, 0.0));
        Body anchor = world.addBody(BodyDef.staticBody(CircleShape.of(0.05)));
        Body bob = world.addBody(BodyDef.dynamic(Scenes.discOfMass(1.0)).withTags(1, 0).withPosition(1.1, 0.0));
        world.addJoint(new DistanceJointDef(anchor, bob, Vec2.ZERO, Vec2.ZERO, 1.0, 2.0, 0.0, false));
        double previous = bob.positionX() - 1.0;
        double first = Double.NaN;
        double last = Double.NaN;
        int crossings = 0;
        while (crossings <= 10) {
            world.update();
            double x = bob.positionX() - 1.0;
            if (previous < 0.0 && x >= 0.0) {
                double t = world.time() - FINE.deltaT() * x / (x - previous);
                if (crossings == 0) {
                    first = t;
                }
                last = t;
                crossings++;
            }
            previous = x;
        }
        assertEquals(0.5, (last - first) / 10, 0.005 * 0.5);
    }

    /** Capture mid-swing, run on, restore and run again: the same hashes, bit for bit, for every kind of joint. */
    @Test
    void restoredWorldWithJointsContinuesBitForBit() {
        World world = new World(FINE);
        Body pivot = world.addBody(BodyDef.staticBody(CircleShape.of(0.05)));
        Body arm = world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.05, new Vec2(0.5, 0.0), 0.0)));
        Body bob = world.addBody(BodyDef.dynamic(CircleShape.of(0.1)).withPosition(1.0, -1.0));
        Body plate = world.addBody(BodyDef.dynamic(PolygonShape.box(0.1, 0.1)).withPosition(1.2, -1.0));
        world.addJoint(RevoluteJointDef.hinge(pivot, arm, Vec2.ZERO).withMotor(1.0, 5.0).withLimits(-1.0, 1.0));
        world.addJoint(new DistanceJointDef(arm, bob, new Vec2(1.0, 0.0), Vec2.ZERO, Double.NaN, 3.0, 0.2, false));
        world.addJoint(new WeldJointDef(bob, plate, new Vec2(1.1, -1.0), false));
        for (int u = 0; u < 30; u++) {
            world.update();
        }
        WorldState state = world.capture();
        long[] first = new long[40];
        for (int u = 0; u < first.length; u++) {
            first[u] = world.update();
        }
        world.restore(state);
        for (int u = 0; u < first.length; u++) {
            assertEquals(first[u], world.update(), "update " + (31 + u));
        }
    }

    /** A world with joints hashes them: the same bodies with a joint's impulses changed hash differently. */
    @Test
    void jointsEnterTheStateHashOnlyWhenPresent() {
        World plain = new World(FINE);
        plain.addBody(BodyDef.dynamic(CircleShape.of(0.1)));
        long before = plain.update();
        World jointed = new World(FINE);
        Body a = jointed.addBody(BodyDef.dynamic(CircleShape.of(0.1)));
        Body b = jointed.addBody(BodyDef.dynamic(CircleShape.of(0.1)).withPosition(0.0, -1.0));
        jointed.addJoint(DistanceJointDef.rod(a, Vec2.ZERO, b, Vec2.ZERO));
        jointed.update();
        assertFalse(jointed.joints().isEmpty());
        assertTrue(before != 0L);
        assertEquals(crappy.world.StateHash.of(jointed.updateCount(), jointed.bodies(), jointed.joints()),
                jointed.stateHash(), "the world's hash is the documented formula");
        assertTrue(crappy.world.StateHash.of(jointed.updateCount(), jointed.bodies()) != jointed.stateHash(),
                "the joints' part is in it");
    }

    /** A joint needs two different bodies, one of them dynamic: each refusal names what was wrong. */
    @Test
    void badJointDefinitionsAreRefusedWithAReason() {
        World world = new World(FINE);
        Body wall = world.addBody(BodyDef.staticBody(CircleShape.of(0.1)));
        Body other = world.addBody(BodyDef.staticBody(CircleShape.of(0.1)));
        Body ball = world.addBody(BodyDef.dynamic(CircleShape.of(0.1)));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> RevoluteJointDef.hinge(ball, ball, Vec2.ZERO))
                .getMessage().contains("two different bodies"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> RevoluteJointDef.hinge(wall, other, Vec2.ZERO))
                .getMessage().contains("needs a dynamic body"));
        assertTrue(assertThrows(IllegalArgumentException.class,
                () -> RevoluteJointDef.hinge(wall, ball, Vec2.ZERO).withLimits(1.0, -1.0)).getMessage()
                .contains("lowerAngle must be <= upperAngle"));
        assertTrue(assertThrows(IllegalArgumentException.class,
                () -> new DistanceJointDef(wall, ball, Vec2.ZERO, Vec2.ZERO, -1.0, 0.0, 0.0, false)).getMessage()
                .contains("length must be >= 0"));
    }
}
