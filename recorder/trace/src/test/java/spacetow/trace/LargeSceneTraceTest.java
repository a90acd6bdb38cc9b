package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A scene file of 50 MB (the pendulum with 50 MB of indentation, still a valid scene) records and
 * replays: format 2 carries the file as an attachment of its bytes, so no JSON string limit applies.
 */
class LargeSceneTraceTest {
    private static final int SIZE = 50 * 1024 * 1024;

    @TempDir
    Path dir;

    @Test
    void aFiftyMegabyteSceneRecordsAndReplays() throws IOException {
        RunInfo pendulum = TraceFiles.pendulum();
        String text = pendulum.sourceText();
        int brace = text.indexOf('{') + 1;
        String large = text.substring(0, brace) + " ".repeat(SIZE - text.length()) + text.substring(brace);
        RunInfo run = Runs.scene("pendulum-large.json", large, Map.of());
        Path out = dir.resolve("large.mcap");
        Recorder.record(run, List.of(), 20, RecordingOptions.defaults(), out);
        Trace trace = TraceReader.read(out);
        assertEquals(SIZE, trace.run().sourceText().length());
        assertTrue(trace.run().sourceText().equals(large), "the file comes back byte for byte");
        assertEquals(run.sourceSha256(), trace.runMetadata().get("level_sha256"));
        ReplayResult result = new Replayer(trace).replay();
        assertNull(result.divergence());
        assertEquals(20, result.statesCompared());
    }
}
