package crappy.world;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.SleepSettings;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import java.lang.ref.WeakReference;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * Bodies that come and go for a long time (a game's crash debris) must leave the engine's memory
 * flat: per-body storage is bounded by the bodies in the world at once, not by the ids given out
 * (ids are never reused), and a body that left is not held.
 */
class PerBodyStorageTest {
    /** Bodies of one wreck: they fall, land on the ground and each other, fall asleep, and are removed. */
    private static final int WRECK = 8;

    @Test
    void storageStaysBoundedByTheBodiesInTheWorldWhileThousandsOfIdsPass() {
        World world = groundWithOneBall();
        int mostInWorld = 0;
        int lastId = 0;
        for (int wreck = 0; wreck < 300; wreck++) {
            List<Body> pieces = dropWreck(world, wreck);
            lastId = pieces.get(WRECK - 1).id();
            mostInWorld = Math.max(mostInWorld, playAndRemove(world, pieces));
        }
        assertEquals(2, world.bodies().size(), "only the ground and the ball are left");
        assertTrue(lastId >= 300 * WRECK, "ids are not reused: the last wreck's last id is " + lastId);
        // Growth doubles the room when it runs out, so it never exceeds twice the most bodies at once (16 at least).
        assertTrue(world.perBodyCapacity() <= Math.max(16, 2 * mostInWorld), "room for " + world.perBodyCapacity()
                + " bodies after " + lastId + " ids, at most " + mostInWorld + " bodies in the world at once");
    }

    @Test
    void bodiesThatLeftAreNotHeld() throws InterruptedException {
        World world = groundWithOneBall();
        List<WeakReference<Body>> gone = new ArrayList<>();
        int mostInWorld = 0;
        for (int wreck = 0; wreck < 60; wreck++) {
            List<Body> pieces = dropWreck(world, wreck);
            if (wreck < 50) {
                pieces.forEach(b -> gone.add(new WeakReference<>(b)));
            }
            mostInWorld = Math.max(mostInWorld, playAndRemove(world, pieces));
        }
        // The collector is asked a few times: one request is not guaranteed to clear every weak reference.
        for (int attempt = 0; attempt < 20 && held(gone) > 0; attempt++) {
            System.gc();
            Thread.sleep(10);
        }
        // A stage's scratch (the last contacts, the bodies woken) may still point at a few bodies until
        // it is next overwritten: bounded by its room, not by the bodies that have left.
        assertTrue(held(gone) <= 2 * mostInWorld, held(gone) + " of the " + gone.size()
                + " bodies of the first 50 wrecks are still held after they left the world");
    }

    private static long held(List<WeakReference<Body>> references) {
        return references.stream().filter(r -> r.get() != null).count();
    }

    private static World groundWithOneBall() {
        World world = new World(WorldConfig.DEFAULT.withIterations(4).withSleep(SleepSettings.ON));
        world.addBody(BodyDef.staticBody(new EdgeShape(new Vec2(-30, 0), new Vec2(30, 0), 0.5)));
        world.addBody(BodyDef.dynamic(CircleShape.of(0.5)).withPosition(20, 0.5)); // stays all along, below the wrecks' ids
        return world;
    }

    /** Lets the pieces land and touch (contacts, callbacks, solver, sleep), removes them; returns the most bodies seen. */
    private static int playAndRemove(World world, List<Body> pieces) {
        int most = 0;
        for (int u = 0; u < 40; u++) {
            world.update();
            most = Math.max(most, world.bodies().size());
        }
        pieces.forEach(world::removeBody);
        world.update();
        return most;
    }

    private static List<Body> dropWreck(World world, int wreck) {
        List<Body> pieces = new ArrayList<>();
        for (int k = 0; k < WRECK; k++) {
            double x = -8 + 2.0 * k + 0.01 * (wreck % 7);
            BodyDef def = k % 2 == 0 ? BodyDef.dynamic(CircleShape.of(0.3))
                    : BodyDef.dynamic(PolygonShape.box(0.3, 0.2));
            pieces.add(world.addBody(def.withPosition(x, 1.0 + 0.1 * k).withVelocity(0.5 - 0.1 * k, -1)));
        }
        return pieces;
    }
}
