package crappy.dynamics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.function.Executable;

/**
 * Force semantics per body type ({@link BodyType}), freezing, and programmer forces and impulses.
 * Velocities after one update of n equal sub-steps are compared with F·deltaT/m to 1e-12 relative:
 * the sum of n equal increments differs from the product only by rounding.
 */
class BodyForceSemanticsTest {
    private static final CircleShape DISC = CircleShape.of(0.5);
    private static final double DT = WorldConfig.DEFAULT_DELTA_T;

    @Test
    void dynamicBodyTakesGravityConnectorsAndProgrammerForces() {
        World world = new World();
        Body ball = world.addBody(BodyDef.dynamic(DISC));
        world.update();
        assertEquals(-9.81 * DT, ball.velocityY(), 1e-12);
        ball.applyForce(2 * ball.mass(), 0.0);
        world.update();
        assertEquals(2 * DT, ball.velocityX(), 1e-12);
        world.update();
        assertEquals(2 * DT, ball.velocityX(), 1e-12, "a force acts for one update only");
    }

    @Test
    void kinematicBodyIgnoresGravityAndConnectorsButTakesProgrammerForces() {
        World world = new World();
        Body anchor = world.addBody(BodyDef.staticBody(DISC).withPosition(10, 0));
        Body platform = world.addBody(BodyDef.kinematic(PolygonShape.box(1, 0.1)).withVelocity(1.0, 0.0));
        world.addConnector(ConnectorDef.between(anchor, platform, 1000).withNaturalLength(1.0));
        world.update();
        assertEquals(1.0, platform.velocityX(), 0.0, "no gravity, no connector pull");
        assertEquals(0.0, platform.velocityY(), 0.0);
        assertEquals(DT, platform.positionX(), 1e-12, "moves with its own velocity");
        platform.applyForce(0.0, platform.mass());
        platform.applyTorque(platform.inertia());
        world.update();
        assertEquals(DT, platform.velocityY(), 1e-12, "programmer force accepted");
        assertEquals(DT, platform.angularVelocity(), 1e-12, "programmer torque accepted");
        assertEquals(0.0, platform.solverInverseMass());
        assertEquals(0.0, platform.solverInverseInertia());
    }

    @Test
    void staticBodyRefusesEverything() {
        World world = new World();
        Body wall = world.addBody(BodyDef.staticBody(DISC).withPosition(1, 2));
        wall.applyForce(100, 100);
        wall.applyImpulse(100, 100);
        wall.applyTorque(5);
        wall.applyAngularImpulse(5);
        world.update();
        assertEquals(new Vec2(1, 2), wall.position());
        assertEquals(Vec2.ZERO, wall.velocity());
        assertEquals(0.0, wall.angularVelocity());
        assertThrows(IllegalStateException.class, () -> wall.setVelocity(1, 0));
        assertThrows(IllegalStateException.class, () -> wall.setTransform(0, 0, 0));
        assertEquals(0.0, wall.solverInverseMass());
    }

    @Test
    void frozenPositionAndRotationHoldUntilReleased() {
        World world = new World();
        Body payload = world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(0, 5)
                .withAngularVelocity(3.0).withFrozen(true, true));
        payload.applyImpulse(10, 10);
        payload.applyAngularImpulse(10);
        world.update();
        assertEquals(new Vec2(0, 5), payload.position());
        assertEquals(0.0, payload.angle());
        assertEquals(0.0, payload.angularVelocity(), "frozen rotation discards the initial spin");
        assertEquals(0.0, payload.solverInverseMass());
        assertEquals(0.0, payload.solverInverseInertia());
        payload.setPositionFrozen(false);
        world.update();
        assertEquals(-9.81 * DT, payload.velocityY(), 1e-12, "falls once released");
        assertEquals(0.0, payload.angle(), "rotation still frozen");
        assertTrue(payload.solverInverseMass() > 0.0);
    }

    @Test
    void impulseAtAnOffCentrePointSpinsAtOnce() {
        World world = new World();
        Body box = world.addBody(BodyDef.dynamic(PolygonShape.box(1, 1)).withPosition(3, 0));
        box.applyImpulseAtLocalPoint(0.0, 2.0, 1.0, 0.0);
        assertEquals(2.0 / box.mass(), box.velocityY(), 1e-15);
        assertEquals(2.0 / box.inertia(), box.angularVelocity(), 1e-15);
        Body other = world.addBody(BodyDef.dynamic(PolygonShape.box(1, 1)).withPosition(3, 0));
        other.applyImpulseAtWorldPoint(0.0, 2.0, 4.0, 0.0);
        assertEquals(box.angularVelocity(), other.angularVelocity(), 1e-15, "world point (4, 0) = local (1, 0)");
    }

    @Test
    void forceAtAPointAddsItsTorqueForOneUpdate() {
        World world = new World(WorldConfig.DEFAULT.withGravity(0, 0));
        Body box = world.addBody(BodyDef.dynamic(PolygonShape.box(1, 1)));
        box.applyForceAtWorldPoint(0.0, box.mass(), 1.0, 0.0);
        world.update();
        assertEquals(DT, box.velocityY(), 1e-12);
        assertEquals(box.mass() / box.inertia() * DT, box.angularVelocity(), 1e-12);
    }

    @Test
    void teleportPlacesTheOriginAndTurnsTheShapeWithIt() {
        World world = new World();
        Body disc = world.addBody(BodyDef.dynamic(new CircleShape(new Vec2(1, 0), 0.5)));
        assertEquals(new Vec2(1, 0), disc.centerOfMass());
        disc.setTransform(2, 3, DMath.PI / 2);
        assertEquals(2.0, disc.positionX(), 1e-15);
        assertEquals(3.0, disc.positionY(), 1e-15);
        assertEquals(2.0, disc.centerOfMassX(), 1e-15, "local (1, 0) turned a quarter is (0, 1)");
        assertEquals(4.0, disc.centerOfMassY(), 1e-15);
    }

    @Test
    void viewIsReadOnlyAndLive() {
        World world = new World();
        Object data = "ship";
        Body ship = world.addBody(BodyDef.dynamic(DISC).withUserData(data).withTags(0b101, 0b011).withIntangible(true));
        BodyView view = ship.view();
        Object asObject = view;
        assertTrue(!(asObject instanceof Body), "a view cannot be cast back to the body");
        assertEquals(ship.id(), view.id());
        assertEquals(data, view.userData());
        assertEquals(0b101, view.tags());
        assertEquals(0b011, view.canCollideWith());
        assertTrue(view.isIntangible());
        world.update();
        assertEquals(ship.velocity(), view.velocity(), "live: follows the body");
        assertEquals(ship.position(), view.transform().position());
    }

    @Test
    void nonFiniteForcesAndImpulsesAreRejectedWithFieldAndValue() {
        World world = new World();
        Body ball = world.addBody(BodyDef.dynamic(DISC));
        assertMessage(() -> ball.applyForce(Double.NaN, 0), "force must be finite but was (NaN, 0.0)");
        assertMessage(() -> ball.applyForceAtWorldPoint(1, 0, Double.POSITIVE_INFINITY, 0),
                "world point must be finite but was (Infinity, 0.0)");
        assertMessage(() -> ball.applyForceAtLocalPoint(1, 0, 0, Double.NaN), "local point must be finite");
        assertMessage(() -> ball.applyTorque(Double.NEGATIVE_INFINITY), "torque must be finite but was -Infinity");
        assertMessage(() -> ball.applyImpulse(0, Double.NaN), "impulse must be finite but was (0.0, NaN)");
        assertMessage(() -> ball.applyAngularImpulse(Double.NaN), "angular impulse must be finite but was NaN");
        assertMessage(() -> ball.setVelocity(Double.NaN, 0), "body vx must be finite but was NaN");
        assertMessage(() -> ball.setAngularVelocity(Double.POSITIVE_INFINITY), "body angularVelocity must be finite");
        assertMessage(() -> ball.setTransform(0, Double.NaN, 0), "body y must be finite but was NaN");
        // Nothing half-applied.
        assertEquals(Vec2.ZERO, ball.velocity());
    }

    static void assertMessage(Executable call, String expected) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, call);
        assertTrue(e.getMessage().contains(expected), "message '" + e.getMessage() + "' should contain '" + expected + "'");
    }
}
