package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.io.IOException;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.InputScript;
import spacetow.mcap.Channel;
import spacetow.mcap.Message;

/**
 * A trace cut short inside an update (a chunk closed by size between an update's input and its
 * state, then the recorder killed): the reader ends the trace at the last update whose state
 * survived, and the replay verifies every recovered state.
 */
class CutShortTraceTest {
    private static final long CUT_AFTER = 400;

    @TempDir
    Path dir;

    @Test
    void aTraceWhoseLastUpdatesLostTheirStatesReplaysUpToItsLastState() throws IOException {
        InputScript script = TraceFiles.script(TraceFiles.script(2, "lose"));
        Path full = dir.resolve("full.mcap");
        RunInfo run = Runs.level(2, "level2-lose.txt", TraceFiles.read(TraceFiles.script(2, "lose")), Map.of(), 1);
        Recorder.record(run, script.frames(), script.size(), RecordingOptions.defaults(), full);
        Path cut = dir.resolve("cut.mcap");
        copyCut(full, cut, run.config().deltaT());

        Trace trace = TraceReader.read(cut);
        assertEquals(CUT_AFTER, trace.updates(), "the trace ends at its last state");
        assertEquals(2, trace.inputsPastEnd(), "two inputs past the last state");
        ReplayResult result = new Replayer(trace).replay();
        assertNull(result.divergence());
        assertEquals(CUT_AFTER, result.statesCompared(), "every recovered state is verified");
    }

    /**
     * Copies {@code in} to {@code out} as if the file had ended part-way through update
     * {@code CUT_AFTER + 2}: everything up to {@code CUT_AFTER}, then only the inputs and events of
     * the next two updates, none of their states.
     */
    static void copyCut(Path in, Path out, double deltaT) throws IOException {
        long lastState = TraceFormat.logTime(CUT_AFTER, deltaT);
        long lastInput = TraceFormat.logTime(CUT_AFTER + 2, deltaT);
        Set<Integer> stateChannels = new HashSet<>();
        McapRecordCopy.copy(in, out, r -> {
            if (r instanceof Channel c && (c.topic().equals(TraceFormat.STATE) || c.topic().equals(TraceFormat.KEYFRAMES))) {
                stateChannels.add(c.id());
            }
            if (r instanceof Message m && m.logTime() > (stateChannels.contains(m.channelId()) ? lastState : lastInput)) {
                return null;
            }
            return r;
        });
    }
}
