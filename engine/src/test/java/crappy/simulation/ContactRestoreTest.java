package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.WarmStartState;
import crappy.geometry.CircleShape;
import crappy.world.World;
import crappy.world.WorldConfig;
import crappy.world.WorldState;
import java.util.Arrays;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Restoring a snapshot taken in the middle of a stack with a bouncing ball continues bit for bit,
 * because it includes the warm-start cache and the configuration with its contact settings. With
 * {@link ImpulseTiming#THIS_ITERATION} the per-iteration start velocities and displacements are
 * scratch, rebuilt every solve, so they need not be in it. The two timings give different runs.
 */
class ContactRestoreTest {
    private static final WorldConfig THIS_ITERATION = CoarseSettings.config(Integrator.RK4, 1.0 / 60, 1, 2,
            ImpulseTiming.THIS_ITERATION);

    private static long[] hashes(World w, int updates) {
        long[] h = new long[updates];
        for (int i = 0; i < updates; i++) {
            h[i] = w.update();
        }
        return h;
    }

    private static World scene(WorldConfig config) {
        World w = new World(config);
        StackTest.stack(w);
        ContactScenes.dynamic(w, CircleShape.of(0.3), 0.2, 12, 0.4, 0.7);
        return w;
    }

    /** The default configuration with a keyframe after 200 updates; same-iteration impulses with one after 150. */
    static Stream<Arguments> settings() {
        return Stream.of(Arguments.of(CoarseSettings.named(WorldConfig.DEFAULT), 200),
                Arguments.of(CoarseSettings.named(THIS_ITERATION), 150));
    }

    @ParameterizedTest(name = "{0}, keyframe at {1}")
    @MethodSource("settings")
    void restoreMidRunContinuesBitIdentically(WorldConfig config, int keyframeAt) {
        World w = scene(config);
        hashes(w, keyframeAt);
        WorldState keyframe = w.capture();
        assertEquals(config, keyframe.config(), "the keyframe carries the configuration");
        assertTrue(keyframe.contacts().size() > 10, "the keyframe must hold warm-start data, had "
                + keyframe.contacts().size());
        long[] original = hashes(w, 300);
        w.restore(keyframe);
        assertArrayEquals(original, hashes(w, 300), "restored run");

        World fresh = scene(config);
        hashes(fresh, keyframeAt);
        assertArrayEquals(original, hashes(fresh, 300), "the same scene twice gives the same hashes");
        System.out.printf("%s restore: 300 updates after the keyframe bit-identical, final hash %016x%n",
                CoarseSettings.label(config), original[original.length - 1]);
    }

    @Test
    void withoutTheWarmStartCacheTheRunDiverges() {
        World w = scene(WorldConfig.DEFAULT);
        hashes(w, 200);
        WorldState k = w.capture();
        long[] original = hashes(w, 50);
        w.restore(new WorldState(k.dynamics(), WarmStartState.EMPTY, k.updateCount(), k.timeBase(),
                k.timeBaseCount(), k.timeDeltaT(), k.stateHash(), k.config()));
        assertFalse(Arrays.equals(original, hashes(w, 50)), "the cache is state: dropping it must show");
    }

    @Test
    void theTimingChangesTheRun() {
        long[] next = hashes(scene(THIS_ITERATION.withContacts(CoarseSettings.contacts(ImpulseTiming.NEXT_ITERATION))), 50);
        long[] now = hashes(scene(THIS_ITERATION), 50);
        assertFalse(Arrays.equals(next, now), "NEXT_ITERATION and THIS_ITERATION gave the same states");
    }
}
