package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.Optional;
import spacetow.game.GameSession;

/**
 * {@link GameSession}s for a game run, built exactly as the replayer builds them (the run's embedded
 * level, with the run's world configuration and seed), so a viewer or renderer stepping one with the
 * trace's inputs reproduces the recorded states bit for bit.
 */
public final class TraceSessions {
    private TraceSessions() {
    }

    /** The session of {@code run} before its first update; rejects a scene run, which has no game session. */
    public static GameSession gameSession(RunInfo run) {
        return gameSimulation(run).session();
    }

    /**
     * The session of {@code run} resumed from one of its {@code /keyframes} messages, as
     * {@code replay --from} resumes it: stepping it on from there gives the recorded states. Empty
     * when the keyframe carries no game state (traces written before keyframes had it).
     */
    public static Optional<GameSession> resumedAt(RunInfo run, JsonNode keyframe, long update) {
        GameSimulation simulation = gameSimulation(run);
        if (!simulation.canRestore(keyframe)) {
            return Optional.empty();
        }
        simulation.restore(keyframe, "/keyframes message of update " + update);
        return Optional.of(simulation.session());
    }

    private static GameSimulation gameSimulation(RunInfo run) {
        if (!run.kind().equals("game")) {
            throw new IllegalArgumentException("run of " + run.sourceFile() + " is a plain scene, expected a game run");
        }
        return (GameSimulation) Simulations.build(run);
    }
}
