package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.WarmStartState;
import crappy.geometry.CircleShape;
import crappy.world.World;
import crappy.world.WorldState;
import java.util.Arrays;
import org.junit.jupiter.api.Test;

/** Restoring a snapshot taken mid-contact continues bit for bit, because it includes the warm-start cache. */
class ContactRestoreTest {
    private static long[] hashes(World w, int updates) {
        long[] h = new long[updates];
        for (int i = 0; i < updates; i++) {
            h[i] = w.update();
        }
        return h;
    }

    private static World scene() {
        World w = new World();
        StackTest.stack(w);
        ContactScenes.dynamic(w, CircleShape.of(0.3), 0.2, 12, 0.4, 0.7);
        return w;
    }

    @Test
    void restoreContinuesBitIdenticallyWithContacts() {
        World w = scene();
        hashes(w, 200);
        WorldState keyframe = w.capture();
        assertTrue(keyframe.contacts().size() > 10, "the keyframe must hold warm-start data, had "
                + keyframe.contacts().size());
        long[] original = hashes(w, 300);
        w.restore(keyframe);
        assertArrayEquals(original, hashes(w, 300));

        World fresh = scene();
        hashes(fresh, 200);
        assertArrayEquals(original, hashes(fresh, 300), "the same scene twice gives the same hashes");
    }

    @Test
    void withoutTheWarmStartCacheTheRunDiverges() {
        World w = scene();
        hashes(w, 200);
        WorldState k = w.capture();
        long[] original = hashes(w, 50);
        w.restore(new WorldState(k.dynamics(), WarmStartState.EMPTY, k.updateCount(), k.timeBase(),
                k.timeBaseCount(), k.timeDeltaT(), k.stateHash(), k.config()));
        assertFalse(Arrays.equals(original, hashes(w, 50)), "the cache is state: dropping it must show");
    }
}
