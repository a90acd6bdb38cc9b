package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.geometry.CircleShape;
import crappy.world.World;
import crappy.world.WorldConfig;
import crappy.world.WorldState;
import java.util.Arrays;
import org.junit.jupiter.api.Test;

/**
 * Determinism with {@link ImpulseTiming#THIS_ITERATION}: a snapshot taken in the middle of a
 * stack with a bouncing ball, restored, continues bit for bit (the per-iteration start
 * velocities and displacements are scratch, rebuilt every solve; the snapshot carries the
 * configuration with its contact settings). The two timings give different runs.
 */
class ThisIterationRestoreTest {
    private static final WorldConfig CONFIG = CoarseSettings.config(Integrator.RK4, 1.0 / 60, 1, 2,
            ImpulseTiming.THIS_ITERATION);

    private static World scene(WorldConfig config) {
        World w = new World(config);
        StackTest.stack(w);
        ContactScenes.dynamic(w, CircleShape.of(0.3), 0.2, 12, 0.4, 0.7);
        return w;
    }

    private static long[] hashes(World w, int updates) {
        long[] h = new long[updates];
        for (int i = 0; i < updates; i++) {
            h[i] = w.update();
        }
        return h;
    }

    @Test
    void restoreMidRunContinuesBitIdentically() {
        World w = scene(CONFIG);
        hashes(w, 150);
        WorldState keyframe = w.capture();
        assertEquals(ImpulseTiming.THIS_ITERATION, keyframe.config().contacts().timing());
        assertTrue(keyframe.contacts().size() > 10, "the keyframe must hold warm-start data, had "
                + keyframe.contacts().size());
        long[] original = hashes(w, 300);
        w.restore(keyframe);
        assertArrayEquals(original, hashes(w, 300), "restored run");

        World fresh = scene(CONFIG);
        hashes(fresh, 150);
        assertArrayEquals(original, hashes(fresh, 300), "the same scene twice");
        System.out.printf("THIS_ITERATION restore: 300 updates after the keyframe bit-identical, final hash %016x%n",
                original[original.length - 1]);
    }

    @Test
    void theTimingChangesTheRun() {
        long[] next = hashes(scene(CONFIG.withContacts(CoarseSettings.contacts(ImpulseTiming.NEXT_ITERATION))), 50);
        long[] now = hashes(scene(CONFIG), 50);
        assertFalse(Arrays.equals(next, now), "NEXT_ITERATION and THIS_ITERATION gave the same states");
    }
}
