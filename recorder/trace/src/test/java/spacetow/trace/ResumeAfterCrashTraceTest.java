package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.function.UnaryOperator;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.game.GameEvent;
import spacetow.input.InputScript;

/**
 * {@code replay --from} a keyframe taken right after the first crash and the first respawn of the
 * level 1 tow-then-lose script, where a wrecked ship's or payload's id is a gap below the next body
 * id: the session resumed from the keyframe rebuilds only the bodies the keyframe names, under
 * their ids, and the replay from there has no divergence: every later state (hash and body
 * fields, recorded after every update) and every later event is the recorded one.
 */
class ResumeAfterCrashTraceTest {
    @TempDir
    Path dir;

    @Test
    void replayFromTheFirstCrashAndRespawnMatchesEveryLaterStateAndEvent() throws IOException {
        Path scriptFile = TraceFiles.script(1, "lose");
        InputScript script = TraceFiles.script(scriptFile);
        RunInfo run = Runs.level(1, scriptFile.getFileName().toString(), TraceFiles.read(scriptFile), Map.of(), 42);
        List<Long> froms = crashesAndRespawns(run, script);
        assertEquals(2, froms.size(), "the level 1 lose script crashes and respawns");
        boolean gapSeen = false;
        for (long from : froms) {
            // Keyframes every `from` updates: the first is the one right after that update.
            Path out = dir.resolve("from" + from + ".mcap");
            Recorder.record(run, script.frames(), script.size(), RecordingOptions.defaults().withKeyframeEvery((int) from), out);
            Trace trace = TraceReader.read(out);
            JsonNode world = trace.keyframes().get(from).get("world");
            gapSeen |= world.get("bodies").size() < world.get("nextBodyId").asInt();
            ReplayResult part = new Replayer(onlyKeyframe(trace, from)).replay(from);
            assertNull(part.divergence(), () -> "from " + from + ": " + part.divergence().describe());
            assertEquals(from, part.resumedFrom());
            assertEquals(trace.updates() - from, part.updatesSimulated(), "from " + from);
            assertEquals(trace.updates() - from, part.statesCompared(), "from " + from);
        }
        assertTrue(gapSeen, "no keyframe after a crash or respawn had an id gap, so this proves nothing");
    }

    /**
     * {@code trace} with its keyframe at {@code from} only, so the replay from there compares every
     * later state and event but no later keyframe: the warm-start cache keeps the friction anchors
     * of points that are not anchored, which the solver never reads and which a resumed world does
     * not have, so a later keyframe's {@code contacts} can differ there while the state does not.
     */
    static Trace onlyKeyframe(Trace trace, long from) {
        return new Trace(trace.run(), trace.runMetadata(), trace.environment(), trace.inputs(), trace.states(),
                trace.events(), new TreeMap<>(Map.of(from, trace.keyframes().get(from))), trace.updates(),
                trace.stateEvery(), trace.keyframeEvery());
    }

    /** The updates (1-based, as traces number them) of the first crash and the first respawn. */
    private static List<Long> crashesAndRespawns(RunInfo run, InputScript script) {
        Simulation simulation = Simulations.build(run, UnaryOperator.identity(), UnaryOperator.identity());
        long crash = 0;
        long respawn = 0;
        for (int k = 1; k <= script.size() && (crash == 0 || respawn == 0); k++) {
            for (GameEvent event : simulation.step(script.frame(k - 1))) {
                if (event instanceof GameEvent.Crash && crash == 0) {
                    crash = k;
                } else if (event instanceof GameEvent.Respawn && respawn == 0) {
                    respawn = k;
                }
            }
        }
        return crash == 0 || respawn == 0 ? List.of() : List.of(crash, respawn);
    }
}
