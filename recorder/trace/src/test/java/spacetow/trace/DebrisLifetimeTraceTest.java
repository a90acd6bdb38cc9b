package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.game.GameEvent;
import spacetow.input.InputScript;

/**
 * A level whose debris lifetime ends within the run: the level 1 tow-then-lose script wrecks the
 * payload (and soon after the ship), and with a one-second lifetime the payload's pieces leave 50
 * updates later. The lifetime travels
 * in the trace with the level's text and each piece's spawning update with the keyframes, so a
 * replay resumed from a keyframe taken while the pieces age removes them at the same update. A
 * keyframe written before debris had a lifetime (no spawning updates) still compares equal.
 */
class DebrisLifetimeTraceTest {
    /** Keyframes ten updates into the pieces' lifetime. */
    private static final long INTO_LIFETIME = 10;

    @TempDir
    Path dir;

    @Test
    void aReplayResumedWhilePiecesAgeRemovesThemAtTheSameUpdate() throws IOException {
        Path scriptFile = TraceFiles.script(1, "lose");
        InputScript script = TraceFiles.script(scriptFile);
        RunInfo shipped = Runs.level(1, scriptFile.getFileName().toString(), TraceFiles.read(scriptFile), Map.of(), 42);
        String text = Runs.withDebris(1, 30, 1.0);
        RunInfo run = new RunInfo(shipped.kind(), "level1-short-lived.json", text, shipped.config(), shipped.seed(),
                shipped.inputSource(), shipped.inputSha256());
        long wreck = firstWreck(run, script);
        assertTrue(wreck > 0, "the lose script no longer wrecks anything");
        long keyframe = wreck + INTO_LIFETIME;

        Path out = dir.resolve("short-lived.mcap");
        Recorder.record(run, script.frames(), script.size(), RecordingOptions.defaults().withKeyframeEvery((int) keyframe), out);
        Trace trace = TraceReader.read(out);
        JsonNode session = trace.keyframes().get(keyframe).get("session");
        assertEquals(6, session.get("debrisBorn").size(), "each piece's spawning update is in the keyframe");
        assertEquals(wreck - 1, session.get("debrisBorn").get(0).asLong(), "spawned during update " + wreck);
        // The ship's wreck follows within the second; its pieces stay when the first wreck's leave.
        assertEquals(6, debrisRows(trace, wreck + 49) - debrisRows(trace, wreck + 50), "the first six stay 50 updates, then leave");

        ReplayResult part = new Replayer(ResumeAfterCrashTraceTest.onlyKeyframe(trace, keyframe)).replay(keyframe);
        assertNull(part.divergence(), () -> "from " + keyframe + ": " + part.divergence().describe());
        assertEquals(keyframe, part.resumedFrom());
    }

    @Test
    void aKeyframeWithoutSpawningUpdatesStillMatches() throws IOException {
        Path scriptFile = TraceFiles.script(1, "lose");
        InputScript script = TraceFiles.script(scriptFile);
        RunInfo run = Runs.level(1, scriptFile.getFileName().toString(), TraceFiles.read(scriptFile), Map.of(), 42);
        long keyframe = firstWreck(run, script) + INTO_LIFETIME;
        Path out = dir.resolve("default.mcap");
        Recorder.record(run, script.frames(), script.size(), RecordingOptions.defaults().withKeyframeEvery((int) keyframe), out);
        Trace trace = TraceReader.read(out);
        TreeMap<Long, JsonNode> older = new TreeMap<>(trace.keyframes());
        ObjectNode frame = older.get(keyframe).deepCopy();
        ((ObjectNode) frame.get("session")).remove("debrisBorn");
        older.put(keyframe, frame);
        Trace asWrittenBefore = new Trace(trace.run(), trace.runMetadata(), trace.environment(), trace.inputs(),
                trace.states(), trace.events(), older, trace.updates(), trace.stateEvery(), trace.keyframeEvery());
        assertFalse(frame.get("session").get("debrisIds").isEmpty(), "the keyframe holds debris");

        ReplayResult full = new Replayer(asWrittenBefore).replay();
        assertNull(full.divergence(), () -> "full replay: " + full.divergence().describe());
        ReplayResult part = new Replayer(ResumeAfterCrashTraceTest.onlyKeyframe(asWrittenBefore, keyframe)).replay(keyframe);
        assertNull(part.divergence(), () -> "from " + keyframe + ": " + part.divergence().describe());
    }

    private static long debrisRows(Trace trace, long update) {
        return trace.states().get(update).bodies().stream().filter(b -> b.role().startsWith("debris")).count();
    }

    /** The update (1-based, as traces number them) of the first debris spawn. */
    private static long firstWreck(RunInfo run, InputScript script) {
        Simulation simulation = Simulations.build(run);
        for (int k = 1; k <= script.size(); k++) {
            for (GameEvent event : simulation.step(script.frame(k - 1))) {
                if (event instanceof GameEvent.DebrisSpawned) {
                    return k;
                }
            }
        }
        return 0;
    }
}
