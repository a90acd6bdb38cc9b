package crappy.world;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyCallbacks;
import crappy.dynamics.BodyDef;
import crappy.dynamics.Connector;
import crappy.dynamics.ConnectorDef;
import crappy.geometry.CircleShape;
import crappy.geometry.LineShape;
import crappy.math.Vec2;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** Queued changes, callbacks, snapshots, configuration overrides and the world's own rules. */
class WorldBehaviourTest {
    private static final CircleShape DISC = CircleShape.of(0.5);

    @Test
    void bodiesJoinAtTheStartOfTheNextUpdateWithIdsInCreationOrder() {
        World world = new World();
        Body a = world.addBody(BodyDef.dynamic(DISC));
        Body b = world.addBody(BodyDef.staticBody(DISC));
        Body c = world.addBody(BodyDef.kinematic(DISC));
        assertEquals(List.of(0, 1, 2), List.of(a.id(), b.id(), c.id()));
        assertTrue(world.bodies().isEmpty(), "queued, not yet applied");
        assertFalse(a.isInWorld());
        world.update();
        assertEquals(List.of(a, b, c), world.bodies());
        assertTrue(a.isInWorld());
        assertEquals(3, world.snapshot().bodies().size());
    }

    @Test
    void removalFiresTheCallbackAndTakesAttachedConnectors() {
        World world = new World();
        List<String> events = new ArrayList<>();
        Body a = world.addBody(BodyDef.dynamic(DISC).withCallbacks(new BodyCallbacks() {
            @Override
            public void removedFromWorld() {
                events.add("a removed");
            }
        }));
        Body b = world.addBody(BodyDef.dynamic(DISC).withPosition(2, 0));
        Connector c = world.addConnector(ConnectorDef.between(a, b, 1.0));
        world.update();
        assertEquals(List.of(c), world.connectors());
        world.removeBody(a);
        world.removeBody(a);
        assertTrue(events.isEmpty(), "nothing happens until the next update");
        world.update();
        assertEquals(List.of("a removed"), events, "fired once even when requested twice");
        assertEquals(List.of(b), world.bodies());
        assertTrue(world.connectors().isEmpty());
        assertFalse(c.isInWorld());
    }

    @Test
    void requestsMadeByCallbacksApplyWithinTheSameUpdate() {
        World world = new World();
        Body[] spawned = new Body[1];
        Body doomed = world.addBody(BodyDef.dynamic(DISC).withCallbacks(new BodyCallbacks() {
            @Override
            public void removedFromWorld() {
                spawned[0] = world.addBody(BodyDef.dynamic(DISC).withPosition(5, 5));
            }
        }));
        world.update();
        world.removeBody(doomed);
        world.update();
        assertTrue(spawned[0].isInWorld(), "added by the callback, applied in the same pass");
        // It fell for the whole update: it joined before integration.
        assertTrue(spawned[0].velocityY() < 0.0);
    }

    @Test
    void connectorToARemovedBodyIsDropped() {
        World world = new World();
        Body a = world.addBody(BodyDef.dynamic(DISC));
        Body b = world.addBody(BodyDef.dynamic(DISC).withPosition(2, 0));
        world.update();
        world.removeBody(b);
        Connector c = world.addConnector(ConnectorDef.between(a, b, 1.0));
        world.update();
        assertFalse(c.isInWorld());
        assertTrue(world.connectors().isEmpty());
    }

    @Test
    void addsFromAnotherThreadAreQueuedAndAllArrive() throws Exception {
        World world = new World(WorldConfig.DEFAULT.withIterations(2));
        int count = 200;
        Thread producer = new Thread(() -> {
            for (int i = 0; i < count; i++) {
                world.addBody(BodyDef.dynamic(DISC).withPosition(i, 0));
            }
        });
        producer.start();
        while (producer.isAlive()) {
            world.update();
        }
        producer.join();
        world.update();
        assertEquals(count, world.bodies().size());
        for (int i = 0; i < count; i++) {
            assertEquals(i, world.bodies().get(i).id(), "id order");
        }
    }

    @Test
    void cannotCollideSetFollowsConnectorsWithCollisionsDisabled() {
        World world = new World();
        Body a = world.addBody(BodyDef.dynamic(DISC));
        Body b = world.addBody(BodyDef.dynamic(DISC).withPosition(2, 0));
        Body c = world.addBody(BodyDef.dynamic(DISC).withPosition(4, 0));
        Connector noCollide = world.addConnector(ConnectorDef.between(a, b, 1.0).withCollisionsEnabled(false));
        world.addConnector(ConnectorDef.between(b, c, 1.0));
        assertFalse(a.cannotCollideWith(b), "not until the connector joins the world");
        world.update();
        assertTrue(a.cannotCollideWith(b));
        assertTrue(b.cannotCollideWith(a));
        assertFalse(b.cannotCollideWith(c), "collisions stay enabled on that connector");
        Connector second = world.addConnector(ConnectorDef.between(b, a, 1.0).withCollisionsEnabled(false));
        world.update();
        world.removeConnector(noCollide);
        world.update();
        assertTrue(a.cannotCollideWith(b), "the second disabled connector still joins them");
        world.removeConnector(second);
        world.update();
        assertFalse(a.cannotCollideWith(b));
        assertFalse(b.cannotCollideWith(a));
    }

    @Test
    void perCallConfigurationOverridesOnlyThatUpdate() {
        World world = new World();
        Body ball = world.addBody(BodyDef.dynamic(DISC));
        WorldConfig upward = WorldConfig.DEFAULT.withGravity(0, 9.81).withDeltaT(0.01);
        world.update(upward);
        assertTrue(ball.velocityY() > 0.0);
        assertSame(WorldConfig.DEFAULT, world.config());
        world.update();
        assertEquals(0.03, world.time(), 1e-15, "0.01 then 0.02");
        assertEquals(2, world.updateCount());
    }

    @Test
    void timeIsUpdateCountTimesDeltaTWithoutAccumulatedRounding() {
        World world = new World(WorldConfig.DEFAULT.withIterations(1).withSubsteps(1));
        for (int i = 0; i < 1000; i++) {
            world.update();
        }
        assertEquals(Double.doubleToRawLongBits(1000 * 0.02), Double.doubleToRawLongBits(world.time()));
    }

    @Test
    void snapshotsAreImmutableCopiesOfACompleteUpdate() {
        World world = new World();
        Body ball = world.addBody(BodyDef.dynamic(DISC));
        WorldSnapshot empty = world.snapshot();
        assertEquals(0, empty.updateCount());
        assertTrue(empty.bodies().isEmpty());
        world.update();
        WorldSnapshot first = world.snapshot();
        assertSame(first, world.snapshot(), "cached until the next update");
        BodySnapshot s = first.body(ball.id());
        assertEquals(ball.positionY(), s.y());
        assertEquals(world.stateHash(), first.stateHash());
        world.update();
        assertNotSame(first, world.snapshot());
        assertEquals(1, first.updateCount(), "an old snapshot does not change");
        assertTrue(first.body(ball.id()).y() > ball.positionY());
        assertThrows(UnsupportedOperationException.class, () -> first.bodies().clear());
    }

    @Test
    void updateIsNotReentrant() {
        World world = new World();
        IllegalStateException[] caught = new IllegalStateException[1];
        Body b = world.addBody(BodyDef.dynamic(DISC).withCallbacks(new BodyCallbacks() {
            @Override
            public void removedFromWorld() {
                caught[0] = assertThrows(IllegalStateException.class, world::update);
            }
        }));
        world.update();
        world.removeBody(b);
        world.update();
        assertTrue(caught[0].getMessage().contains("world is locked: update called during update 2"),
                caught[0].getMessage());
    }

    @Test
    void captureRefusesWhileChangesAreQueued() {
        World world = new World();
        world.addBody(BodyDef.dynamic(DISC));
        IllegalStateException e = assertThrows(IllegalStateException.class, world::capture);
        assertTrue(e.getMessage().contains("1 queued changes"), e.getMessage());
    }

    @Test
    void restoreTakesOutBodiesAddedLaterAndPutsBackRemovedOnes() {
        World world = new World();
        Body kept = world.addBody(BodyDef.dynamic(DISC));
        Body removedLater = world.addBody(BodyDef.dynamic(DISC).withPosition(3, 0));
        world.update();
        WorldState state = world.capture();
        kept.setPositionFrozen(true);
        kept.setUserData("changed");
        kept.setTags(7);
        kept.applyForce(5, 0);
        world.removeBody(removedLater);
        Body addedLater = world.addBody(BodyDef.dynamic(DISC));
        world.update();
        world.restore(state);
        assertEquals(List.of(kept, removedLater), world.bodies());
        assertFalse(addedLater.isInWorld());
        assertFalse(kept.isPositionFrozen(), "flags, tags, user data and pending forces come back too");
        assertEquals(null, kept.userData());
        assertEquals(0, kept.tags());
        WorldState again = world.capture();
        world.update();
        assertEquals(0.0, kept.velocityX(), "the force applied after the capture is gone");
        world.restore(again);
        assertEquals(1, world.updateCount());
        assertEquals(state.stateHash(), world.stateHash());
        Body next = world.addBody(BodyDef.dynamic(DISC));
        assertEquals(2, next.id(), "the id allocator is restored too");
    }

    @Test
    void bodiesOfAnotherWorldAreRefused() {
        World one = new World();
        World other = new World();
        Body foreign = other.addBody(BodyDef.dynamic(DISC));
        Body local = one.addBody(BodyDef.dynamic(DISC));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> one.removeBody(foreign));
        assertTrue(e.getMessage().contains("belongs to a different world"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> one.addConnector(ConnectorDef.between(local, foreign, 1)));
    }

    @Test
    void bodiesAreFoundByIdAndStaleIdsAreRejected() {
        World world = new World();
        Body a = world.addBody(BodyDef.dynamic(DISC));
        Body b = world.addBody(BodyDef.dynamic(DISC).withPosition(3, 0));
        world.update();
        assertSame(b, world.body(1));
        world.removeBody(a);
        world.update();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> world.body(0));
        assertEquals("no body with id 0 is in the world after update 2", e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> world.body(99));
    }

    @Test
    void staticBodiesMayHaveMasslessShapes() {
        World world = new World();
        Body wall = world.addBody(BodyDef.staticBody(new LineShape(new Vec2(-1, 0), new Vec2(1, 0))));
        world.update();
        assertEquals(0.0, wall.mass());
        assertEquals(0.0, wall.positionY());
    }
}
