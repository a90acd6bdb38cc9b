package crappy.world;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.BodyDef;
import crappy.geometry.CircleShape;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;

/**
 * A reader thread taking snapshots while the world updates always sees one complete update: ten
 * identical bodies falling side by side must have bit-identical heights in every snapshot, and
 * update counts never go backwards. (Per-collection locks would let a renderer see a mixture of
 * two updates, which shows as flicker.)
 */
class SnapshotConcurrencyTest {

    @Test
    void readersNeverSeeAHalfPublishedUpdate() throws Exception {
        World world = new World(WorldConfig.DEFAULT.withIterations(5).withGravity(0, 0));
        for (int i = 0; i < 10; i++) {
            // Separate columns, never touching, with the same upward velocity: same height every update.
            world.addBody(BodyDef.dynamic(CircleShape.of(0.2)).withPosition(2.0 * i, 0).withVelocity(0, 1.5));
        }
        AtomicBoolean done = new AtomicBoolean();
        AtomicReference<String> problem = new AtomicReference<>();
        int[] seen = new int[1];
        // The reader must be running before the updates start: on a busy machine it might otherwise
        // not be scheduled until they are over, and the test would check nothing.
        CountDownLatch readerRunning = new CountDownLatch(1);
        Thread reader = new Thread(() -> {
            long lastCount = -1;
            while (!done.get() && problem.get() == null) {
                WorldSnapshot s = world.snapshot();
                if (s.updateCount() < lastCount) {
                    problem.set("update count went back from " + lastCount + " to " + s.updateCount());
                }
                lastCount = s.updateCount();
                for (BodySnapshot b : s.bodies()) {
                    if (Double.doubleToRawLongBits(b.y()) != Double.doubleToRawLongBits(s.bodies().get(0).y())) {
                        problem.set("snapshot of update " + s.updateCount() + " mixes heights " + b.y() + " and "
                                + s.bodies().get(0).y());
                    }
                }
                seen[0]++;
                readerRunning.countDown();
            }
        });
        reader.start();
        assertTrue(readerRunning.await(60, TimeUnit.SECONDS), "reader thread never ran");
        for (int i = 0; i < 2000; i++) {
            world.update();
        }
        done.set(true);
        reader.join();
        assertNull(problem.get());
        assertTrue(seen[0] > 0);
        assertEquals(2000, world.snapshot().updateCount());
    }
}
