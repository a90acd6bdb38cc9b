package spacetow.trace;

import spacetow.game.GameSession;
import spacetow.level.LevelDef;
import spacetow.level.SceneFiles;

/**
 * A fresh {@link GameSession} for a game run, built exactly as the replayer builds one (the run's
 * embedded level, with the run's world configuration and seed), so a viewer or renderer stepping it
 * with the trace's inputs reproduces the recorded states bit for bit.
 */
public final class TraceSessions {
    private TraceSessions() {
    }

    /** The session of {@code run}; rejects a scene run, which has no game session. */
    public static GameSession gameSession(RunInfo run) {
        if (!run.kind().equals("game")) {
            throw new IllegalArgumentException("run of " + run.sourceFile() + " is a plain scene, expected a game run");
        }
        LevelDef level = SceneFiles.parseLevel(run.sourceFile(), run.sourceText());
        return new GameSession(java.util.List.of(Simulations.withConfig(level, run.config())), 0, run.seed());
    }
}
