package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import spacetow.input.InputScript;
import spacetow.mcap.McapIndexedReader;

/**
 * A range of a trace's updates read through the indexes holds exactly what the whole trace holds
 * for those updates (inputs, states, events, keyframes), whether it starts at a keyframe or not,
 * in both formats, indexed or not; a range past the end holds nothing. A range read within a byte
 * budget ends at the update where its messages pass the budget, holding that update whole, so that
 * ranges read one after another hold the trace; an update whose messages alone pass the limit on
 * one update is refused.
 */
class TraceRangesTest {
    @TempDir
    Path dir;

    @ParameterizedTest(name = "format {0}, indexed {1}")
    @CsvSource({"2, true", "2, false", "1, true"})
    void aRangeHoldsWhatTheWholeTraceHoldsForItsUpdates(int format, boolean indexed) throws IOException {
        Path script = TraceFiles.script(1, "crash");
        InputScript input = TraceFiles.script(script);
        RunInfo run = Runs.level(1, "level1-crash.txt", TraceFiles.read(script), Map.of(), 1);
        Path file = dir.resolve("crash.mcap");
        Recorder.record(run, input.frames(), input.size(), RecordingOptions.defaults().withKeyframeEvery(100)
                .withFormatVersion(format).withIndexes(indexed).withFlush(4096, 1.0), file);
        Trace whole = TraceReader.read(file);
        try (McapIndexedReader reader = McapIndexedReader.open(file)) {
            TraceHeader header = TraceRanges.header(reader);
            assertEquals(whole.run(), header.run());
            assertEquals(100, header.keyframeEvery());
            assertEquals(1, header.stateEvery());
            for (long[] range : new long[][] {{0, 100}, {137, 262}, {300, 400}, {390, whole.updates()}}) {
                Trace part = TraceRanges.read(reader, header, range[0], range[1]);
                for (long update = Math.max(1, range[0]); update <= range[1]; update++) {
                    assertEquals(whole.input(update), part.input(update), "input of update " + update);
                    assertEquals(whole.state(update), part.state(update), "state of update " + update);
                    assertEquals(whole.events(update), part.events(update), "events of update " + update);
                    assertEquals(whole.keyframe(update), part.keyframe(update), "keyframe of update " + update);
                }
                assertEquals(whole.states().subMap(range[0], true, range[1], true), part.states());
                assertEquals(Math.min(range[1], whole.updates()), part.updates());
            }
            assertNull(TraceRanges.read(reader, header, whole.updates() + 1, whole.updates() + 50));
            assertThrows(IllegalArgumentException.class, () -> TraceRanges.read(reader, header, 20, 10));
        }
    }

    @ParameterizedTest(name = "indexed {0}")
    @CsvSource({"true", "false"})
    void rangesWithinABudgetEndAtWholeUpdatesAndTogetherHoldTheTrace(boolean indexed) throws IOException {
        Path script = TraceFiles.script(1, "crash");
        InputScript input = TraceFiles.script(script);
        RunInfo run = Runs.level(1, "level1-crash.txt", TraceFiles.read(script), Map.of(), 1);
        Path file = dir.resolve("crash.mcap");
        Recorder.record(run, input.frames(), input.size(), RecordingOptions.defaults().withKeyframeEvery(100)
                .withIndexes(indexed).withFlush(4096, 1.0), file);
        Trace whole = TraceReader.read(file);
        try (McapIndexedReader reader = McapIndexedReader.open(file)) {
            TraceHeader header = TraceRanges.header(reader);
            long budget = 3000;
            long ranges = 0;
            for (long from = 0; from <= whole.updates(); ranges++) {
                TraceRange range = TraceRanges.read(reader, header, from, whole.updates(), budget, 1 << 20);
                assertTrue(range.last() >= from && range.last() <= whole.updates(), "ends at " + range.last());
                for (long update = Math.max(1, from); update <= range.last(); update++) {
                    assertEquals(whole.input(update), range.trace().input(update), "input of update " + update);
                    assertEquals(whole.state(update), range.trace().state(update), "state of update " + update);
                    assertEquals(whole.events(update), range.trace().events(update), "events of update " + update);
                    assertEquals(whole.keyframe(update), range.trace().keyframe(update), "keyframe of update " + update);
                }
                assertEquals(whole.states().subMap(from, true, range.last(), true), range.trace().states());
                from = range.last() + 1;
            }
            assertTrue(ranges > 10, ranges + " ranges of about " + budget + " bytes");
            TraceFormatException tooBig = assertThrows(TraceFormatException.class,
                    () -> TraceRanges.read(reader, header, 50, 60, budget, 20));
            assertEquals("the messages of update 50 pass 20 bytes, expected at most 20 bytes of messages per update"
                    + " (the chunk limit)", tooBig.getMessage());
        }
    }
}
