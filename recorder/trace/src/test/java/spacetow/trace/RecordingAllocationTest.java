package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import spacetow.files.OutputFile;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;
import spacetow.mcap.Message;

/**
 * Recording allocates nothing per update on the simulating thread beyond what the plain
 * simulation allocates and the encoded messages themselves (issue 17): measured with the thread's
 * allocation counter over a window of level 1 without keyframes (updates 550 to 950; keyframes
 * every 500), after a warm-up recording so that one-time initialisation stays out of it. The
 * bound is the payload bytes of the window's messages: a recorder that copied each message into
 * a fresh array would pass it with the arrays' headers alone, and one that built objects per
 * message (builders, records) would pass it further. With contacts, and with contacts and
 * Foxglove's channels (scene, contact arrows, transforms, log) as a user recording for the viewer
 * does.
 */
class RecordingAllocationTest {
    private static final com.sun.management.ThreadMXBean THREADS =
            (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
    private static final long FROM = 550;
    private static final long TO = 950;

    @TempDir
    Path dir;

    static Stream<Arguments> options() {
        return Stream.of(Arguments.of("--contacts", RecordingOptions.defaults().withContacts(true)),
                Arguments.of("--foxglove --contacts", RecordingOptions.defaults().withContacts(true).withFoxglove(true)));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("options")
    void steadyStateRecordingAllocatesLessThanItsMessages(String name, RecordingOptions options) throws IOException {
        Path scriptFile = TraceFiles.script(1, "complete");
        InputScript script = TraceFiles.script(scriptFile);
        RunInfo run = Runs.level(1, scriptFile.getFileName().toString(), TraceFiles.read(scriptFile), Map.of(),
                Runs.DEFAULT_SEED);
        Path file = dir.resolve("level1.mcap");
        record(run, script, options, file);
        long[] recorded = record(run, script, options, file);
        long[] plain = simulate(run, script.frames());
        long added = (recorded[1] - recorded[0]) - (plain[1] - plain[0]);
        long messageBytes = messageBytes(file, run.config().deltaT());
        assertTrue(messageBytes > 0, "the window has messages");
        assertTrue(added <= messageBytes, name + ": recording updates " + FROM + ".." + TO + " allocated " + added
                + " bytes beyond the plain run, more than the " + messageBytes + " bytes of their messages");
    }

    /** The allocation counter at the start of updates FROM and TO of a recording. */
    private static long[] record(RunInfo run, InputScript script, RecordingOptions options, Path file)
            throws IOException {
        long[] marks = new long[2];
        try (OutputFile out = OutputFile.claim(file, true, List.of())) {
            Recorder.record(run, script.frames(), script.size(), options, out, k -> mark(k, marks));
        }
        return marks;
    }

    private static long[] simulate(RunInfo run, List<InputFrame> frames) {
        long[] marks = new long[2];
        Simulation simulation = Simulations.build(run);
        for (int k = 0; k < TO; k++) {
            mark(k + 1, marks);
            simulation.step(frames.get(k));
        }
        return marks;
    }

    private static void mark(long update, long[] marks) {
        if (update == FROM) {
            marks[0] = THREADS.getCurrentThreadAllocatedBytes();
        } else if (update == TO) {
            marks[1] = THREADS.getCurrentThreadAllocatedBytes();
        }
    }

    /** Payload bytes of the messages of updates FROM..TO - 1 (log time = update x deltaT). */
    private static long messageBytes(Path file, double deltaT) {
        long bytes = 0;
        for (Message m : TraceFiles.messages(file)) {
            long update = Math.round(m.logTime() / (deltaT * 1e9));
            if (update >= FROM && update < TO) {
                bytes += m.data().length;
            }
        }
        return bytes;
    }
}
