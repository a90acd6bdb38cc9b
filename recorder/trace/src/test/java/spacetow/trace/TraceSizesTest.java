package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.InputScript;

/** The size breakdown of bench record --sizes names every record type, channel and /state field of a trace. */
class TraceSizesTest {
    @TempDir
    Path dir;

    @Test
    void everyChannelAndStateFieldIsListed() throws IOException {
        Path scriptFile = TraceFiles.script(1, "crash");
        InputScript script = TraceFiles.script(scriptFile);
        RunInfo run = Runs.level(1, scriptFile.getFileName().toString(), TraceFiles.read(scriptFile), Map.of(), 1);
        Path file = dir.resolve("l1.mcap");
        Recorder.record(run, script.frames(), 200, RecordingOptions.defaults().withKeyframeEvery(100), file);
        StringWriter text = new StringWriter();
        TraceSizes.report(new PrintWriter(text), file, 3);
        String report = text.toString();
        assertTrue(report.startsWith(file + ": " + Files.size(file) + " bytes"), report);
        for (String part : new String[] {"Chunk", "MessageIndex", "ChunkIndex", "Schema", "/input ", "/state ",
                "/events ", "/scene ", "/keyframes ", "State.hash", "Body.x", "Body.angular_velocity"}) {
            assertTrue(report.contains("  " + part), part + " missing from\n" + report);
        }
    }
}
