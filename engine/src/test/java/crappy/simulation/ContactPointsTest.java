package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.ContactPoint;
import crappy.dynamics.ContactPoints;
import crappy.geometry.PolygonShape;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * The read-only contact view ({@link World#contactPoints()}, and the reused read-out
 * {@link World#readContactPoints}): a unit box resting on a floor edge
 * has its two bottom corners as points, with the floor's normal, and the normal impulses of one
 * iteration together hold up its weight over that iteration, m·g·h (closed form for a body at
 * rest: the impulse cancels the velocity gravity added). Reading the view changes nothing.
 */
class ContactPointsTest {
    private static final double HALF = 0.5;

    private static World restingBox() {
        World world = new World(WorldConfig.DEFAULT);
        ContactScenes.floor(world, 5, 0.3, 0.0);
        ContactScenes.dynamic(world, PolygonShape.box(HALF, HALF), 0.3, HALF + 0.01, 0.6, 0.0);
        return world;
    }

    @Test
    void aWorldThatHasNotUpdatedHasNoContacts() {
        assertEquals(List.of(), restingBox().contactPoints());
    }

    @Test
    void aRestingBoxIsHeldUpAtBothBottomCornersByItsWeightPerIteration() {
        World world = restingBox();
        for (int u = 0; u < 200; u++) {
            world.update();
        }
        Body floor = world.body(0);
        Body box = world.body(1);
        List<ContactPoint> points = world.contactPoints();
        assertEquals(2, points.size(), points.toString());
        WorldConfig c = world.config();
        double h = c.iterationDeltaT();
        // A resting box sinks to about the solver's 0.5 mm slop, which position correction only
        // approaches (a fraction of the excess per pass), and the narrow phase measures it after
        // the iteration's fall: twice the slop bounds both.
        double depth = 2 * 0.0005;
        double total = 0;
        for (ContactPoint p : points) {
            assertEquals(floor.id(), p.bodyA());
            assertEquals(box.id(), p.bodyB());
            assertEquals(0.0, p.normalX(), 1e-12, "the floor's normal points up, from A to B");
            assertEquals(1.0, p.normalY(), 1e-12);
            assertTrue(Math.abs(p.separation()) <= depth, "separation " + p.separation());
            assertEquals(0.0, p.y(), depth, "midway between the surfaces");
            assertEquals(HALF, Math.abs(p.x() - box.position().x()), 1e-6, "a bottom corner");
            total += p.normalImpulse();
        }
        double weightImpulse = box.mass() * Math.abs(c.gravity().y()) * h;
        // At rest the support cancels exactly what gravity added in the iteration; 1e-6 relative
        // leaves room for the rounding of a settled solve, nothing more.
        assertEquals(weightImpulse, total, 1e-6 * weightImpulse);
        for (ContactPoint p : points) {
            assertEquals(0.0, p.tangentImpulse(), 1e-9 * weightImpulse, "no sideways push on a level floor");
        }
    }

    @Test
    void theReusedReadOutHoldsTheViewsPointsBitForBitUpdateAfterUpdate() {
        World world = restingBox();
        ContactPoints read = new ContactPoints();
        world.readContactPoints(read);
        assertEquals(0, read.count(), "no update yet");
        for (int u = 0; u < 100; u++) {
            world.update();
            world.readContactPoints(read);
            List<ContactPoint> points = world.contactPoints();
            assertEquals(points.size(), read.count(), "update " + (u + 1));
            for (int i = 0; i < points.size(); i++) {
                // Records compare their doubles by their bits (Double.compare), so equal means the same bits.
                assertEquals(points.get(i), read.point(i), "update " + (u + 1) + ", point " + i);
            }
        }
    }

    @Test
    void readingContactsEveryUpdateLeavesTheRunBitForBitUnchanged() {
        World read = restingBox();
        World untouched = restingBox();
        ContactPoints readOut = new ContactPoints();
        for (int u = 0; u < 300; u++) {
            read.update();
            read.contactPoints();
            read.readContactPoints(readOut);
            untouched.update();
            assertEquals(untouched.stateHash(), read.stateHash(), "update " + (u + 1));
        }
    }
}
