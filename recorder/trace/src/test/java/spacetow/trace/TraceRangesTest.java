package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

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
 * in both formats, indexed or not; a range past the end holds nothing.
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
}
