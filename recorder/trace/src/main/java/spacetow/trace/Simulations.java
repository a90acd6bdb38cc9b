package spacetow.trace;

import crappy.world.WorldConfig;
import java.util.function.UnaryOperator;
import spacetow.level.LevelDef;
import spacetow.level.SceneDef;
import spacetow.level.SceneFiles;
import spacetow.level.WorldDef;

/** Builds the {@link Simulation} a {@link RunInfo} describes, with its configuration in force. */
final class Simulations {
    private Simulations() {
    }

    /** The simulation of {@code run}; {@code levelHook} may alter the parsed level or scene (tests only). */
    static Simulation build(RunInfo run, UnaryOperator<SceneDef> sceneHook, UnaryOperator<LevelDef> levelHook) {
        if (run.kind().equals("scene")) {
            SceneDef scene = sceneHook.apply(SceneFiles.parseScene(run.sourceFile(), run.sourceText()));
            return new SceneSimulation(scene, run.config());
        }
        LevelDef level = levelHook.apply(SceneFiles.parseLevel(run.sourceFile(), run.sourceText()));
        return new GameSimulation(withConfig(level, run.config()), run.seed());
    }

    static Simulation build(RunInfo run) {
        return build(run, UnaryOperator.identity(), UnaryOperator.identity());
    }

    /** {@code level} with its world configuration replaced by {@code config}. */
    static LevelDef withConfig(LevelDef level, WorldConfig config) {
        return level.withWorld(WorldDef.of(config));
    }
}
