package spacetow.bench;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.world.WorldConfig;
import java.io.IOException;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import spacetow.level.AccuracyDef;
import spacetow.level.EngineDefs;
import spacetow.level.SceneDef;
import spacetow.level.SceneFiles;

/**
 * {@code spacetow tune} on three scenes with different needs (fixtures/scenes/tune-*.json): a
 * bouncing ball that needs 5 cm, an oscillator whose energy must follow the reference to 1e-6 and
 * a stack that needs 1 mm. For each, the chosen setting, run again on its own, meets the stated
 * accuracy against the reference run, and every grid point the tuning measured as cheaper fails
 * it (or the chosen is the cheapest point of the grid).
 */
class SceneTuningTest {
    private static final Map<String, SceneTuning.Result> RESULTS = new HashMap<>();
    private static final int UPDATES = 150;

    @BeforeAll
    static void tuneTheThreeScenes() throws IOException {
        for (String name : new String[] {"tune-drop", "tune-spring", "tune-stack"}) {
            RESULTS.put(name, SceneTuning.tune(scene(name), UPDATES, 1, done -> {
            }));
        }
    }

    static SceneDef scene(String name) throws IOException {
        Path root = Path.of(System.getProperty("spacetow.repo.root", "../.."));
        return SceneFiles.readScene(root.resolve("fixtures/scenes/" + name + ".json"));
    }

    @Test
    void theChosenSettingMeetsTheStatedAccuracyWhenRunAgainstTheReference() throws IOException {
        for (Map.Entry<String, SceneTuning.Result> entry : RESULTS.entrySet()) {
            SceneDef scene = scene(entry.getKey());
            SceneTuning.Candidate chosen = entry.getValue().chosen().orElseThrow();
            WorldConfig base = EngineDefs.worldConfig(scene.world());
            SceneTrack reference = SceneTrack.run(scene, SceneTuning.configOf(SceneTuning.REFERENCE, base), UPDATES);
            SceneTrack run = SceneTrack.run(scene, chosen.config(), UPDATES);
            AccuracyDef accuracy = scene.accuracy().orElseThrow();
            assertTrue(run.stable && accuracy.metBy(run.positionError(reference), run.energyError(reference)),
                    entry.getKey() + ": " + chosen.label() + " misses " + accuracy);
        }
    }

    @Test
    void everyCheaperGridPointFailsTheAccuracy() {
        for (Map.Entry<String, SceneTuning.Result> entry : RESULTS.entrySet()) {
            SceneTuning.Candidate chosen = entry.getValue().chosen().orElseThrow();
            for (SceneTuning.Candidate c : entry.getValue().candidates()) {
                if (c.microsPerUpdate() < chosen.microsPerUpdate()) {
                    assertFalse(c.meets(), entry.getKey() + ": " + c.label() + " is cheaper than " + chosen.label()
                            + " and meets the accuracy");
                }
            }
        }
    }

    @Test
    void theTightScenesRuleOutTheGridsCheapestSettings() {
        for (String name : new String[] {"tune-spring", "tune-stack"}) {
            long failing = RESULTS.get(name).candidates().stream().filter(c -> !c.meets()).count();
            assertTrue(failing > 0, name + ": every grid point meets its accuracy, so it does not test the choice");
        }
    }

    @Test
    void theThreeScenesNeedDifferentSettings() {
        String drop = RESULTS.get("tune-drop").chosen().orElseThrow().label();
        String spring = RESULTS.get("tune-spring").chosen().orElseThrow().label();
        String stack = RESULTS.get("tune-stack").chosen().orElseThrow().label();
        assertNotEquals(spring, stack);
        assertTrue(!drop.equals(spring) || !drop.equals(stack), drop + " chosen for all three scenes");
    }
}
