package spacetow.bench.extremes;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.geometry.CircleShape;
import crappy.math.Vec2;
import crappy.world.NonFiniteStateException;
import crappy.world.World;
import crappy.world.WorldConfig;
import crappy.world.WorldState;
import org.junit.jupiter.api.Test;

/**
 * Degenerate and non-finite input is refused with a message naming the field and the value; a
 * non-finite value arising inside an update is caught at its end, names the update, body and
 * field, and never reaches the published snapshot or state hash (docs/stability.md).
 */
class BadInputExtremesTest {

    @Test
    void degenerateInputIsRefusedWithAClearMessage() {
        for (BadInput.Case c : BadInput.degenerate()) {
            assertTrue(c.refused(), () -> c.attempt() + " was accepted");
            assertTrue(c.message().contains(" must ") || c.message().contains(" needs "),
                    () -> c.attempt() + ": message does not say what was expected: " + c.message());
        }
    }

    @Test
    void nonFiniteUserValuesAreRefusedAtTheApi() {
        for (BadInput.Case c : BadInput.nonFiniteInput()) {
            assertTrue(c.refused(), () -> c.attempt() + " was accepted");
            assertTrue(c.message().contains("finite") && (c.message().contains("NaN") || c.message().contains("Infinity")),
                    () -> c.attempt() + ": message does not name the value: " + c.message());
        }
    }

    @Test
    void nonFiniteValuesArisingInsideAreCaught() {
        for (BadInput.Case c : BadInput.nonFiniteInside()) {
            assertTrue(c.refused(), () -> c.attempt() + " never became non-finite");
            assertTrue(c.message().matches("update \\d+: body 1 field \\w+ became (NaN|-?Infinity).*"), c.message());
        }
    }

    /** A truncation rule returning NaN from update 3 on: updates 1 and 2 are published, update 3 is not. */
    @Test
    void failedUpdatePublishesNothingAndRefusesToContinueUntilRestored() {
        World world = new World(WorldConfig.DEFAULT.withGravity(0, 0));
        Body anchor = world.addBody(BodyDef.staticBody(CircleShape.of(0.1)).withTags(0, 0));
        Body disc = world.addBody(BodyDef.dynamic(CircleShape.of(0.1)).withPosition(1.5, 0).withTags(0, 0));
        boolean[] poison = {false};
        world.addConnector(ConnectorDef.between(anchor, disc, 10).withAnchors(Vec2.ZERO, Vec2.ZERO).withNaturalLength(1)
                .withTruncation(x -> poison[0] ? Double.NaN : x));
        world.update();
        world.update();
        WorldState good = world.capture();
        long hash = world.stateHash();
        poison[0] = true;
        NonFiniteStateException e = assertThrows(NonFiniteStateException.class, world::update);
        assertEquals(3, e.update());
        assertEquals("body", e.owner());
        assertEquals(disc.id(), e.id());
        assertEquals("x", e.field());
        assertTrue(Double.isNaN(e.value()));
        assertEquals(2, world.updateCount());
        assertEquals(2, world.snapshot().updateCount());
        assertEquals(hash, world.stateHash());
        assertEquals(hash, world.snapshot().stateHash());
        assertTrue(world.snapshot().bodies().stream().allMatch(b -> Double.isFinite(b.x()) && Double.isFinite(b.vx())));
        IllegalStateException refused = assertThrows(IllegalStateException.class, world::update);
        assertTrue(refused.getMessage().startsWith("world failed: update 3: body 1 field x became NaN"),
                refused.getMessage());
        assertThrows(IllegalStateException.class, world::capture);

        poison[0] = false;
        world.restore(good);
        world.update();
        assertEquals(3, world.updateCount());
        assertTrue(Double.isFinite(disc.centerOfMassX()));
    }

    /** An infinite tension (overflow of k·stretch) is reported on the connector when no body value is bad yet. */
    @Test
    void infiniteTensionIsReportedOnTheConnector() {
        World world = new World(WorldConfig.DEFAULT.withGravity(0, 0));
        Body a = world.addBody(BodyDef.staticBody(CircleShape.of(0.1)).withTags(0, 0));
        Body b = world.addBody(BodyDef.kinematic(CircleShape.of(0.1)).withPosition(2, 0).withTags(0, 0));
        world.addConnector(ConnectorDef.between(a, b, Double.MAX_VALUE).withAnchors(Vec2.ZERO, Vec2.ZERO)
                .withNaturalLength(0));
        NonFiniteStateException e = assertThrows(NonFiniteStateException.class, world::update);
        assertEquals("connector", e.owner());
        assertEquals("tension", e.field());
        assertEquals("update 1: connector 0 field tension became Infinity (expected a finite value)", e.getMessage());
    }
}
