package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.game.GameEvent;
import spacetow.input.InputScript;

/**
 * A level whose debris bound is smaller than what its play leaves: the level 1 tow-then-lose
 * script wrecks the payload and then the ship, twelve pieces against a bound of six, so the
 * update after the second wreck removes the six oldest. The bound travels in the trace with the
 * level's text; a full replay and a replay resumed from the keyframe between the wreck and the
 * removal both match every recorded state and event.
 */
class DebrisRemovalTraceTest {
    private static final int BOUND = 6;

    @TempDir
    Path dir;

    @Test
    void replayAndResumeAcrossARemovalMatchEveryStateAndEvent() throws IOException {
        Path scriptFile = TraceFiles.script(1, "lose");
        InputScript script = TraceFiles.script(scriptFile);
        RunInfo shipped = Runs.level(1, scriptFile.getFileName().toString(), TraceFiles.read(scriptFile), Map.of(), 42);
        String text = shipped.sourceText().replace("\"game\": {", "\"game\": {\n    \"debris\": { \"maxPieces\": " + BOUND + " },");
        assertTrue(!text.equals(shipped.sourceText()), "the level text has no game object to bound");
        RunInfo run = new RunInfo(shipped.kind(), shipped.sourceFile(), text, shipped.config(), shipped.seed(),
                shipped.inputSource(), shipped.inputSha256());
        long wreck = secondWreck(run, script);
        assertTrue(wreck > 0, "the lose script no longer wrecks both the payload and the ship");

        Path out = dir.resolve("bounded.mcap");
        Recorder.record(run, script.frames(), script.size(), RecordingOptions.defaults().withKeyframeEvery((int) wreck), out);
        Trace trace = TraceReader.read(out);
        assertEquals(text, trace.run().sourceText(), "the bound travels in the trace");
        assertEquals(2 * BOUND, trace.keyframes().get(wreck).get("session").get("debrisIds").size());
        assertEquals(debrisRows(trace, wreck) - BOUND, debrisRows(trace, wreck + 1), "the update after the wreck removes the excess");

        ReplayResult full = new Replayer(trace).replay();
        assertNull(full.divergence(), () -> "full replay: " + full.divergence().describe());
        ReplayResult part = new Replayer(ResumeAfterCrashTraceTest.onlyKeyframe(trace, wreck)).replay(wreck);
        assertNull(part.divergence(), () -> "from " + wreck + ": " + part.divergence().describe());
        assertEquals(wreck, part.resumedFrom());
        assertEquals(trace.updates() - wreck, part.statesCompared());
    }

    private static long debrisRows(Trace trace, long update) {
        return trace.states().get(update).bodies().stream().filter(b -> b.role().startsWith("debris")).count();
    }

    /** The update (1-based, as traces number them) of the second debris spawn. */
    private static long secondWreck(RunInfo run, InputScript script) {
        Simulation simulation = Simulations.build(run);
        int spawns = 0;
        for (int k = 1; k <= script.size(); k++) {
            for (GameEvent event : simulation.step(script.frame(k - 1))) {
                if (event instanceof GameEvent.DebrisSpawned && ++spawns == 2) {
                    return k;
                }
            }
        }
        return 0;
    }
}
