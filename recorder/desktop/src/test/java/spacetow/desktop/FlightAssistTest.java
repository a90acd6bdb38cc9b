package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.Control;
import spacetow.input.InputFrame;
import spacetow.level.SceneFiles;
import spacetow.trace.LiveRecording;
import spacetow.trace.RecordingOptions;
import spacetow.trace.Replayer;
import spacetow.trace.RunInfo;
import spacetow.trace.Runs;
import spacetow.trace.Trace;
import spacetow.trace.TraceReader;

class FlightAssistTest {
    @TempDir
    Path dir;

    @Test
    void everyLevelTakesTheAssistAndARecordingWithItReplaysExactly() throws Exception {
        for (int n = 1; n <= Attempts.levels(); n++) {
            RunInfo assisted = FlightAssist.applied(Runs.level(n, "keyboard", "", Map.of(), 0));
            assertEquals(FlightAssist.ANGULAR_DAMPING,
                    SceneFiles.parseLevel(assisted.sourceFile(), assisted.sourceText()).shipAngularDamping());
        }
        RunInfo run = FlightAssist.applied(Runs.level(1, "keyboard", "", Map.of(), 0));
        Path out = dir.resolve("assisted.mcap");
        LiveRecording recording = LiveRecording.start(run, RecordingOptions.defaults(), out);
        for (int i = 0; i < 15; i++) {
            recording.step(InputFrame.NONE.with(Control.LEFT));
        }
        double spun = recording.session().ship().angularVelocity();
        for (int i = 0; i < 45; i++) {
            recording.step(InputFrame.NONE);
        }
        double spin = recording.session().ship().angularVelocity();
        recording.finish();
        // (1 - 3 × 0.02)^45 = 0.062: the spin has all but died away once the key is let go.
        assertTrue(spun > 0.5 && spin < 0.07 * spun, "spin " + spun + " rad/s fell to " + spin);
        Trace trace = TraceReader.read(out);
        assertTrue(trace.run().sourceText().contains("\"angularDamping\": 3.0"), "the trace carries the assist");
        assertTrue(new Replayer(trace).replay().matches());
    }
}
