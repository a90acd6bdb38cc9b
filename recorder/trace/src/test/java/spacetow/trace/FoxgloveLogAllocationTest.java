package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.management.ManagementFactory;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import spacetow.game.GameEvent;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;

/**
 * Encoding the {@code /foxglove/log} message of an event (its description, "update 12: crash
 * what=ship where=(1.5, 2.25) hit=walls", and the Log around it) allocates nothing on the
 * recording's thread: measured with the thread's allocation counter over every event of level 1
 * won and crashed and level 2 won (fuel, crashes, debris, the tow), encoded a second time after a
 * first pass has grown the reused buffers and worked out each decimal exponent's constants.
 */
class FoxgloveLogAllocationTest {
    private static final com.sun.management.ThreadMXBean THREADS =
            (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();

    @Test
    void describingAndEncodingEventsAllocatesNothing() {
        List<long[]> updates = new ArrayList<>();
        List<GameEvent> events = new ArrayList<>();
        collect(1, "complete", updates, events);
        collect(1, "crash", updates, events);
        collect(2, "complete", updates, events);
        assertTrue(events.stream().map(GameEvent::kind).distinct().count() >= 6, "kinds of event: "
                + events.stream().map(GameEvent::kind).distinct().toList());

        ProtoBuffer buffer = new ProtoBuffer();
        EventDescription description = new EventDescription();
        long firstPass = encodeAll(updates, events, buffer, description);
        long before = THREADS.getCurrentThreadAllocatedBytes();
        long secondPass = encodeAll(updates, events, buffer, description);
        long allocated = THREADS.getCurrentThreadAllocatedBytes() - before;
        assertEquals(firstPass, secondPass, "the same bytes both times");
        assertEquals(0, allocated, events.size() + " events' log messages (" + secondPass + " bytes) allocated "
                + allocated + " bytes");
    }

    /** Encodes every event's log message; returns the bytes encoded, a check that the work is done. */
    private static long encodeAll(List<long[]> updates, List<GameEvent> events, ProtoBuffer buffer,
            EventDescription description) {
        long bytes = 0;
        for (int i = 0, n = events.size(); i < n; i++) {
            long update = updates.get(i)[0];
            FoxgloveProto.log(TraceFormat.logTime(update, 0.02), update, events.get(i), buffer, description);
            bytes += buffer.size();
        }
        return bytes;
    }

    private static void collect(int level, String ending, List<long[]> updates, List<GameEvent> events) {
        Path file = TraceFiles.script(level, ending);
        InputScript script = TraceFiles.script(file);
        Simulation simulation = Simulations.build(Runs.level(level, file.getFileName().toString(),
                TraceFiles.read(file), Map.of(), Runs.DEFAULT_SEED));
        List<InputFrame> frames = script.frames();
        for (int k = 1; k <= frames.size(); k++) {
            for (GameEvent event : simulation.step(frames.get(k - 1))) {
                updates.add(new long[] {k});
                events.add(event);
            }
        }
    }
}
