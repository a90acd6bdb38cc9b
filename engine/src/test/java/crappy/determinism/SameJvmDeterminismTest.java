package crappy.determinism;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.dynamics.Integrator;
import crappy.world.StateHash;
import crappy.world.WorldConfig;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.EnumSource;

/** The same scene twice in one JVM, and pinned hashes that print the actual value before failing. */
class SameJvmDeterminismTest {

    @ParameterizedTest
    @EnumSource(Integrator.class)
    void sameSceneTwiceGivesTheSameHashAtEveryUpdate(Integrator integrator) {
        WorldConfig config = DeterminismScene.light(integrator);
        long[] first = DeterminismScene.hashes(config, 500);
        long[] second = DeterminismScene.hashes(config, 500);
        assertArrayEquals(first, second);
    }

    @Test
    void defaultConfigurationTwiceGivesTheSameHashes() {
        assertArrayEquals(DeterminismScene.hashes(WorldConfig.DEFAULT, 300),
                DeterminismScene.hashes(WorldConfig.DEFAULT, 300));
    }

    /** Worlds share no mutable state: four running at once on four threads give the sequential hashes. */
    @Test
    void concurrentWorldsOnSeveralThreadsGiveTheSameHashes() throws Exception {
        WorldConfig config = DeterminismScene.light(Integrator.RK4);
        long[] sequential = DeterminismScene.hashes(config, 300);
        ExecutorService pool = Executors.newFixedThreadPool(4);
        try {
            List<Future<long[]>> runs = new ArrayList<>();
            for (int i = 0; i < 4; i++) {
                runs.add(pool.submit(() -> DeterminismScene.hashes(config, 300)));
            }
            for (Future<long[]> run : runs) {
                assertArrayEquals(sequential, run.get());
            }
        } finally {
            pool.shutdownNow();
        }
    }

    /**
     * Pinned: the hash after 400 updates of the scene at the light configuration. A change here
     * means simulation results changed; if that was intended, re-pin with the printed value and say
     * why in the commit.
     */
    @ParameterizedTest
    @CsvSource({
        "SEMI_IMPLICIT_EULER, 2aa1a290ecbc3567",
        "IMPROVED_EULER, 437a195ef21c161d",
        "RK4, bf159a3bdf72457e"})
    void pinnedHashAfter400Updates(Integrator integrator, String pinned) {
        long[] hashes = DeterminismScene.hashes(DeterminismScene.light(integrator), 400);
        String actual = StateHash.hex(hashes[399]);
        System.out.println("pinned hash " + integrator + " after 400 updates: actual " + actual + ", pinned " + pinned);
        assertEquals(pinned, actual, integrator + " hash after 400 updates");
    }
}
