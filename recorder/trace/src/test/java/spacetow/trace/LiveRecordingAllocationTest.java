package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;
import spacetow.mcap.Message;

/**
 * A game recorded while it is played ({@link LiveRecording}, the window's {@code play --record} and
 * F5) allocates nothing per update on the game's thread beyond what the plain game allocates and
 * the encoded messages themselves (issue 17), as {@link RecordingAllocationTest} shows of
 * {@link Recorder}: measured with the thread's allocation counter over updates 550 to 950 of
 * level 1 (keyframes every 500, so none in the window), after a warm-up recording. A recording
 * that took a snapshot of the world per update, or queued a record per update for a thread of its
 * own, allocates several times the window's message bytes.
 */
class LiveRecordingAllocationTest {
    private static final com.sun.management.ThreadMXBean THREADS =
            (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
    private static final int FROM = 550;
    private static final int TO = 950;

    @TempDir
    Path dir;

    @Test
    void steadyStateLiveRecordingAllocatesLessThanItsMessages() throws Exception {
        Path scriptFile = TraceFiles.script(1, "complete");
        InputScript script = TraceFiles.script(scriptFile);
        RunInfo run = Runs.level(1, "keyboard", "", Map.of(), Runs.DEFAULT_SEED);
        Path file = dir.resolve("live.mcap");
        record(run, script.frames(), dir.resolve("warm-up.mcap"));
        long recorded = record(run, script.frames(), file);
        long plain = simulate(run, script.frames());
        long added = recorded - plain;
        long messageBytes = messageBytes(file, run.config().deltaT());
        assertTrue(messageBytes > 0, "the window has messages");
        assertTrue(added <= messageBytes, "recording updates " + FROM + ".." + TO + " while playing allocated " + added
                + " bytes beyond the plain game, more than the " + messageBytes + " bytes of their messages");
    }

    /** Bytes the thread allocated stepping updates FROM..TO - 1 of a live recording to {@code out}. */
    private static long record(RunInfo run, List<InputFrame> frames, Path out) throws Exception {
        LiveRecording recording = LiveRecording.start(run, RecordingOptions.defaults(), out);
        long start = 0;
        long end = 0;
        for (int k = 1; k <= TO; k++) {
            if (k == FROM) {
                start = THREADS.getCurrentThreadAllocatedBytes();
            }
            if (k == TO) {
                end = THREADS.getCurrentThreadAllocatedBytes();
            }
            recording.step(frames.get(k - 1));
        }
        recording.finish();
        return end - start;
    }

    /** Bytes the thread allocated stepping updates FROM..TO - 1 of the same game, not recorded. */
    private static long simulate(RunInfo run, List<InputFrame> frames) {
        spacetow.game.GameSession session = TraceSessions.gameSession(run);
        long start = 0;
        long end = 0;
        for (int k = 1; k <= TO; k++) {
            if (k == FROM) {
                start = THREADS.getCurrentThreadAllocatedBytes();
            }
            if (k == TO) {
                end = THREADS.getCurrentThreadAllocatedBytes();
            }
            session.step(frames.get(k - 1));
        }
        return end - start;
    }

    /** Payload bytes of the messages of updates FROM..TO - 1 (log time = update x deltaT). */
    private static long messageBytes(Path file, double deltaT) throws IOException {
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
