package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * Body sleeping ({@link SleepSettings}): when bodies fall asleep, that an asleep body is exactly
 * frozen, and that everything which should wake one does, early enough that the physics after the
 * wake is the physics of a body that never slept.
 *
 * <p>deltaT is 1/64 s, a power of two, so the still time after k updates is exactly k/64 and the
 * update at which a body falls asleep is known exactly: timeToSleep 0.5 s is 32 updates.
 */
class SleepingTest {
    private static final double DELTA_T = 1.0 / 64.0;
    private static final int UPDATES_TO_SLEEP = 32;

    private static WorldConfig config(double gravity) {
        return new WorldConfig(new Vec2(0.0, -gravity), DELTA_T, 1, 4, Integrator.RK4,
                CoarseSettings.contacts(ImpulseTiming.THIS_ITERATION), SleepSettings.ON);
    }

    private static Body ground(World w) {
        return w.addBody(BodyDef.staticBody(PolygonShape.box(20.0, 0.5)).withPosition(0.0, -0.5).withMaterial(0.0, 0.5));
    }

    /** A unit box resting on the ground (its bottom at y = 0), left to settle until it sleeps. */
    private static Body restingBox(World w, double x, double y) {
        return w.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(x, y + 0.5).withMaterial(0.0, 0.5));
    }

    /** A unit box on the ground, run until it has fallen asleep. */
    private static Body asleepBoxOnGround(World w) {
        ground(w);
        Body box = restingBox(w, 0.0, 0.0);
        runUntilAsleep(w, box);
        return box;
    }

    private static void run(World w, int updates) {
        for (int i = 0; i < updates; i++) {
            w.update();
        }
    }

    private static void runUntilAsleep(World w, Body... bodies) {
        for (int i = 0; i < 2000 && !allAsleep(bodies); i++) {
            w.update();
        }
        assertTrue(allAsleep(bodies), "the bodies must fall asleep within 2000 updates");
    }

    private static boolean allAsleep(Body... bodies) {
        for (Body b : bodies) {
            if (!b.isAsleep()) {
                return false;
            }
        }
        return true;
    }

    @Test
    void aStillBodyFallsAsleepExactlyWhenItsStillTimeReachesTimeToSleep() {
        World w = new World(config(9.81));
        ground(w);
        Body box = restingBox(w, 0.0, 0.0);
        // a box placed on its support with same-iteration impulses never moves (RestingBoxTest)
        for (int k = 1; k < UPDATES_TO_SLEEP; k++) {
            w.update();
            assertFalse(box.isAsleep(), "asleep too early, after update " + k);
            assertEquals(k * DELTA_T, box.stillTime(), 0.0, "still time after update " + k);
        }
        w.update();
        assertTrue(box.isAsleep(), "asleep after update " + UPDATES_TO_SLEEP);
        assertEquals(0.0, box.velocityX(), 0.0);
        assertEquals(0.0, box.velocityY(), 0.0);
        assertEquals(0.0, box.angularVelocity(), 0.0);
    }

    @Test
    void anAsleepBodyIsFrozenBitForBit() {
        World w = new World(config(9.81));
        Body box = asleepBoxOnGround(w);
        long x = Double.doubleToRawLongBits(box.positionX());
        long y = Double.doubleToRawLongBits(box.positionY());
        long angle = Double.doubleToRawLongBits(box.angle());
        run(w, 1000);
        assertTrue(box.isAsleep());
        assertEquals(x, Double.doubleToRawLongBits(box.positionX()));
        assertEquals(y, Double.doubleToRawLongBits(box.positionY()));
        assertEquals(angle, Double.doubleToRawLongBits(box.angle()));
    }

    /**
     * A body in flight is still only near its apex, for 2·tol/g = 2 ms at tol 0.01 m/s, and a
     * pendulum only at its turning points: neither stays still for 0.5 s, so neither sleeps.
     */
    @Test
    void movingBodiesNeverSleep() {
        World w = new World(config(9.81));
        Body thrown = w.addBody(BodyDef.dynamic(CircleShape.of(0.1)).withPosition(-50.0, 0.0).withVelocity(0.0, 30.0));
        Body anchor = w.addBody(BodyDef.staticBody(CircleShape.of(0.05)).withPosition(50.0, 10.0));
        Body bob = w.addBody(BodyDef.dynamic(CircleShape.of(0.1)).withPosition(51.0, 10.0));
        w.addConnector(ConnectorDef.between(anchor, bob, 2000.0));
        double maxStill = 0.0;
        for (int i = 0; i < 6 * 64; i++) {
            w.update();
            assertFalse(thrown.isAsleep() || bob.isAsleep(), "nothing sleeps, update " + (i + 1));
            maxStill = Math.max(maxStill, Math.max(thrown.stillTime(), bob.stillTime()));
        }
        assertTrue(maxStill < 2 * DELTA_T, "still at most an update or so at a turning point: " + maxStill);
    }

    /**
     * Equal masses, e = 1, no friction, no gravity: a ball at u hitting a resting box head-on stops
     * and the box leaves at u (momentum and energy both conserved). The box is asleep until the
     * ball comes within contact distance; it must wake before the impulse, or it would act as a wall.
     */
    @Test
    void aSleeperHitHeadOnTakesTheWholeMomentumOfAnElasticHit() {
        World w = new World(config(0.0));
        Body box = w.addBody(BodyDef.dynamic(CircleShape.of(0.5)).withPosition(0.0, 0.0).withMaterial(1.0, 0.0));
        runUntilAsleep(w, box);
        double u = 3.0;
        Body ball = w.addBody(BodyDef.dynamic(CircleShape.of(0.5)).withPosition(-4.0, 0.0).withVelocity(u, 0.0)
                .withMaterial(1.0, 0.0));
        boolean asleepBeforeTheHit = false;
        for (int i = 0; i < 128; i++) {
            asleepBeforeTheHit |= box.isAsleep() && ball.positionX() > -2.0;
            w.update();
        }
        assertTrue(asleepBeforeTheHit, "the box slept until the ball was close");
        assertFalse(box.isAsleep());
        double m = box.mass();
        assertEquals(m * u, m * box.velocityX() + ball.mass() * ball.velocityX(), 1e-12 * m * u, "momentum");
        assertEquals(0.5 * m * u * u, 0.5 * m * square(box.velocityX()) + 0.5 * ball.mass() * square(ball.velocityX()),
                1e-9 * m * u * u, "energy");
        assertEquals(u, box.velocityX(), 1e-9 * u, "the box leaves at the ball's speed");
        assertEquals(0.0, ball.velocityX(), 1e-9 * u, "the ball stops");
    }

    /** A hit on the top of a sleeping stack wakes the whole stack in that update; a box standing apart sleeps on. */
    @Test
    void wakingSpreadsThroughAnIslandAndStopsAtItsEdge() {
        World w = new World(config(9.81));
        ground(w);
        List<Body> stack = new ArrayList<>();
        for (int i = 0; i < 5; i++) {
            stack.add(restingBox(w, 0.0, i * 1.0));
        }
        Body apart = restingBox(w, 6.0, 0.0);
        runUntilAsleep(w, stack.get(0), stack.get(1), stack.get(2), stack.get(3), stack.get(4), apart);
        stack.get(4).applyImpulse(0.0, 0.0); // any disturbance of the top box
        w.update();
        for (Body b : stack) {
            assertFalse(b.isAsleep(), b + " of the stack woke");
        }
        assertTrue(apart.isAsleep(), "the box standing apart is another island");
    }

    /**
     * Removing the support wakes what it held: the top box falls freely, d = ½·g·t², within one
     * update's travel (the update in which it woke is the only one in question).
     */
    @Test
    void removingASupportWakesWhatItHeld() {
        double g = 9.81;
        World w = new World(config(g));
        Body support = restingBox(w, 0.0, 0.0);
        w.addBody(BodyDef.staticBody(PolygonShape.box(0.2, 0.2)).withPosition(0.0, -0.2));
        Body top = restingBox(w, 0.0, 1.0);
        runUntilAsleep(w, support, top);
        double y0 = top.positionY();
        w.removeBody(support);
        int updates = 16;
        run(w, updates);
        assertFalse(top.isAsleep());
        double t = updates * DELTA_T;
        double fallen = y0 - top.positionY();
        assertEquals(0.5 * g * t * t, fallen, g * t * DELTA_T, "free fall after the support went");
    }

    /** A kinematic platform at rest lets what stands on it sleep; once it moves, that wakes and rides along. */
    @Test
    void aMovingKinematicBodyWakesWhatItCarries() {
        World w = new World(config(9.81));
        Body platform = w.addBody(BodyDef.kinematic(PolygonShape.box(5.0, 0.5)).withPosition(0.0, -0.5)
                .withMaterial(0.0, 0.8));
        Body box = restingBox(w, 0.0, 0.0);
        runUntilAsleep(w, box);
        assertFalse(platform.isAsleep(), "kinematic bodies never sleep");
        platform.setVelocity(1.0, 0.0);
        w.update();
        assertFalse(box.isAsleep(), "the box woke the update the platform started");
        run(w, 64);
        assertFalse(box.isAsleep(), "a box carried along keeps moving, so stays awake");
        assertEquals(1.0, box.velocityX(), 1e-6, "static friction carries the box at the platform's speed");
    }

    @Test
    void aConnectorWakesBothEnds() {
        World w = new World(config(9.81));
        ground(w);
        Body a = restingBox(w, -1.0, 0.0);
        Body b = restingBox(w, 1.0, 0.0);
        w.addConnector(ConnectorDef.between(a, b, 100.0).withDamping(1.0));
        runUntilAsleep(w, a, b);
        b.applyImpulse(0.5, 0.0);
        assertFalse(a.isAsleep(), "the connector joins the two into one island, which wakes as one");
    }

    @Test
    void changingWhatABodyIsWakesItAndRepeatingItDoesNot() {
        World w = new World(config(9.81));
        Body box = asleepBoxOnGround(w);
        box.setTags(box.tags());
        box.setIntangible(box.isIntangible());
        box.setPositionFrozen(box.isPositionFrozen());
        assertTrue(box.isAsleep(), "setting a value it already has changes nothing");
        box.setTags(box.tags() | 2);
        assertFalse(box.isAsleep(), "a new collision filter");
        for (Runnable disturbance : List.<Runnable>of(() -> box.applyForce(0.0, 1.0), () -> box.applyImpulse(1.0, 0.0),
                () -> box.setVelocity(0.0, 0.0), () -> box.setTransform(box.positionX(), box.positionY(), 0.0),
                () -> box.applyTorque(1.0), box::wake)) {
            runUntilAsleep(w, box);
            disturbance.run();
            assertFalse(box.isAsleep());
            assertEquals(0.0, box.stillTime(), 0.0, "waking restarts the still time");
        }
    }

    @Test
    void anUpdateWithSleepingOffWakesEverything() {
        World w = new World(config(9.81));
        Body box = asleepBoxOnGround(w);
        w.update(w.config().withSleep(SleepSettings.OFF));
        assertFalse(box.isAsleep());
        double still = box.stillTime();
        w.update(w.config().withSleep(SleepSettings.OFF));
        assertEquals(still, box.stillTime(), 0.0, "with sleeping off the still time does not advance");
    }

    private static double square(double v) {
        return v * v;
    }
}
