package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.InputScript;
import spacetow.mcap.Attachment;
import spacetow.mcap.Channel;
import spacetow.mcap.Header;
import spacetow.mcap.McapRecord;
import spacetow.mcap.McapStreamReader;
import spacetow.mcap.McapWriter;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.Message;
import spacetow.mcap.Metadata;
import spacetow.mcap.ReadOptions;
import spacetow.mcap.Schema;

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
    private static void copyCut(Path in, Path out, double deltaT) throws IOException {
        long lastState = TraceFormat.logTime(CUT_AFTER, deltaT);
        long lastInput = TraceFormat.logTime(CUT_AFTER + 2, deltaT);
        Set<Integer> stateChannels = new HashSet<>();
        try (InputStream input = Files.newInputStream(in); OutputStream output = Files.newOutputStream(out);
                McapWriter writer = new McapWriter(output, McapWriterOptions.defaults())) {
            McapStreamReader reader = new McapStreamReader(input, ReadOptions.defaults());
            for (McapRecord r = reader.next(); r != null; r = reader.next()) {
                if (r instanceof Header h) {
                    writer.writeHeader(h);
                } else if (r instanceof Metadata m) {
                    writer.writeMetadata(m);
                } else if (r instanceof Attachment a) {
                    writer.writeAttachment(new Attachment(a.logTime(), a.createTime(), a.name(), a.mediaType(), a.data()));
                } else if (r instanceof Schema s) {
                    writer.writeSchema(s);
                } else if (r instanceof Channel c) {
                    writer.writeChannel(c);
                    if (c.topic().equals(TraceFormat.STATE) || c.topic().equals(TraceFormat.KEYFRAMES)) {
                        stateChannels.add(c.id());
                    }
                } else if (r instanceof Message m
                        && m.logTime() <= (stateChannels.contains(m.channelId()) ? lastState : lastInput)) {
                    writer.writeMessage(m);
                }
            }
            writer.finish();
        }
    }
}
