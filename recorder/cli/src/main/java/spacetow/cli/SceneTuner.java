package spacetow.cli;

import java.nio.file.Path;
import java.util.Locale;
import java.util.function.IntConsumer;
import spacetow.bench.SceneTuning;
import spacetow.input.FormatException;
import spacetow.level.SceneDef;
import spacetow.level.SceneFiles;

/**
 * Reads a scene that states its accuracy and tunes it ({@link SceneTuning}), for {@code tune} and
 * {@code sim --tuned}; a scene without an {@code accuracy} object, or one that does not read, is
 * bad input.
 */
final class SceneTuner {
    private SceneTuner() {
    }

    /** The scene in {@code file} (text {@code text}), which must state an accuracy. */
    static SceneDef sceneWithAccuracy(Path file, String text, String option) {
        SceneDef scene;
        try {
            scene = SceneFiles.parseScene(file.getFileName().toString(), text);
        } catch (FormatException e) {
            throw new UserInputException(e.getMessage(), e);
        }
        if (scene.accuracy().isEmpty()) {
            throw new UserInputException(option + " needs a scene that states its accuracy, but " + file
                    + " has no \"accuracy\" object (docs/scene-format.md#accuracy)");
        }
        return scene;
    }

    /** Most updates a tuning run may cover: every grid point's run is kept in memory update by update. */
    static final long MAX_UPDATES = 100_000;

    static SceneTuning.Result tune(SceneDef scene, long updates, int rounds, IntConsumer progress) {
        if (updates < 1 || updates > MAX_UPDATES) {
            throw new UserInputException("--updates must be from 1 to " + MAX_UPDATES + " for tuning but was " + updates);
        }
        try {
            return SceneTuning.tune(scene, (int) updates, rounds, progress);
        } catch (IllegalArgumentException e) {
            throw new UserInputException(e.getMessage(), e);
        }
    }

    /** One candidate on one line: its setting, cost and both errors. */
    static String describe(SceneTuning.Candidate c) {
        return String.format(Locale.ROOT, "%s: %.2f us per update, position error %.3e, energy error %.3e%s", c.label(),
                c.microsPerUpdate(), c.positionError(), c.energyError(), c.stable() ? "" : " (blew up)");
    }
}
