package spacetow.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** How many untimed runs {@code bench scene} makes before timing, by how much of each run is awake. */
class SceneWarmUpTest {
    /** The untimed runs made when each run has {@code awakePerRun} awake updates of {@code updatesPerRun}. */
    private static int warmUpRuns(int awakePerRun, int updatesPerRun) {
        int runs = 1;
        int awake = awakePerRun;
        while (SceneBenchmark.warmsUpAgain(runs, awake, updatesPerRun)) {
            runs++;
            awake += awakePerRun;
        }
        return runs;
    }

    @Test
    void aSceneThatNeverSleepsWarmsUpForThreeRuns() {
        assertEquals(3, warmUpRuns(600, 600));
        assertEquals(3, warmUpRuns(6000, 6000));
    }

    @Test
    void aShortAwakePhaseWarmsUpUntilItHasMadeAsManyAwakeUpdatesAsAnAwakeScene() {
        // the sleeping pyramid: awake for 53 updates of 600; 34 runs make 1802 awake updates
        assertEquals(34, warmUpRuns(53, 600));
        assertEquals(4, warmUpRuns(500, 600));
    }

    @Test
    void aSceneAsleepAtOnceStopsAfterTheUpdateCap() {
        assertEquals(SceneBenchmark.MAX_WARMUP_UPDATES / 600, warmUpRuns(0, 600));
        assertEquals(SceneBenchmark.MAX_WARMUP_UPDATES / 6000, warmUpRuns(0, 6000));
    }
}
