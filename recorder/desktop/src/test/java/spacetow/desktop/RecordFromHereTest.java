package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;
import spacetow.trace.ReplayResult;
import spacetow.trace.Replayer;
import spacetow.trace.Trace;
import spacetow.trace.TraceReader;

/**
 * F5 in the window ({@link Attempts#recordFromHere}): an attempt played unrecorded for a while is
 * recorded from its current state on; the trace starts with a keyframe of that update, replays,
 * and a second F5 changes nothing.
 */
class RecordFromHereTest {
    private static final int PLAYED = 240;

    @TempDir
    Path dir;

    @Test
    void anUnrecordedAttemptIsRecordedFromItsCurrentUpdateOn() throws Exception {
        List<InputFrame> frames = InputScript.read(TestTraces.fixture("level1-complete.txt")).frames();
        Attempts attempts = Attempts.unrecorded(1, dir);
        Attempt attempt = attempts.start(1, false);
        for (int i = 0; i < PLAYED; i++) {
            attempt.step(frames.get(i));
        }
        assertFalse(attempt.isRecorded());
        Path file = attempts.recordFromHere(attempt);
        assertEquals(dir.resolve("level1-from-" + PLAYED + ".mcap"), file);
        assertTrue(attempt.isRecorded());
        assertEquals(PLAYED, attempt.session().updates(), "the recording's session continues from the same update");
        assertNull(attempts.recordFromHere(attempt), "an attempt is recorded once");
        for (int i = PLAYED; i < PLAYED + 300; i++) {
            attempt.step(frames.get(i));
        }
        attempts.finish(attempt);
        assertTrue(attempts.report().get(0).startsWith("recorded 300 updates of level 1 to " + file), attempts.report().toString());

        Trace trace = TraceReader.read(file);
        assertEquals(PLAYED + 1, trace.firstUpdate());
        assertEquals(PLAYED, (long) trace.keyframes().firstKey());
        ReplayResult replay = new Replayer(trace).replay();
        assertTrue(replay.matches(), () -> replay.divergence().describe());
        assertEquals(300, replay.statesCompared());
        assertTrue(Files.exists(file));
    }
}
