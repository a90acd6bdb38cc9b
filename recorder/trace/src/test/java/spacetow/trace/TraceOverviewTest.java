package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.SortedMap;
import java.util.TreeMap;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import spacetow.mcap.ReadOptions;

/**
 * The overview of a trace, counted one chunk at a time, says what a whole read of it says: the
 * run, the metadata, how many updates, states, keyframes and events of each kind (a damaged trace
 * is refused by both alike: ProtobufTraceErrorsTest).
 */
class TraceOverviewTest {
    @TempDir
    static Path dir;

    static Stream<Path> traces() throws IOException {
        Path scene = dir.resolve("pendulum-v1.mcap");
        Recorder.record(TraceFiles.pendulum(), List.of(), 300,
                RecordingOptions.defaults().withFormatVersion(TraceFormat.VERSION_1).withKeyframeEvery(50), scene);
        Path contacts = dir.resolve("pendulum-contacts.mcap");
        Recorder.record(TraceFiles.pendulum(), List.of(), 120, RecordingOptions.defaults().withContacts(true)
                .withStateEvery(7), contacts);
        try (Stream<Path> golden = Files.list(TraceFiles.root().resolve("golden"))) {
            return Stream.concat(Stream.of(scene, contacts),
                    golden.filter(p -> p.toString().endsWith(".mcap")).sorted().toList().stream());
        }
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("traces")
    void theOverviewCountsWhatAWholeReadHolds(Path file) throws IOException {
        Trace whole = TraceReader.read(file);
        TraceOverview overview = TraceReader.overview(file, ReadOptions.defaults());
        assertEquals(whole.run(), overview.run());
        assertEquals(whole.runMetadata(), overview.runMetadata());
        assertEquals(whole.environment(), overview.environment());
        assertEquals(whole.updates(), overview.updates());
        assertEquals(whole.firstUpdate(), overview.firstUpdate());
        assertEquals(whole.states().size(), overview.states());
        assertEquals(whole.keyframes().size(), overview.keyframes());
        assertEquals(whole.stateEvery(), overview.stateEvery());
        assertEquals(whole.keyframeEvery(), overview.keyframeEvery());
        assertEquals(whole.eventCount(), overview.eventCount());
        assertEquals(kinds(whole), overview.eventKinds());
    }

    @Test
    void theGoldensHaveEventsToCount() throws IOException {
        TraceOverview crash = TraceReader.overview(TraceFiles.root().resolve("golden/level1-crash.mcap"),
                ReadOptions.defaults());
        assertTrue(crash.eventCount() > 0, crash.eventKinds().toString());
    }

    private static SortedMap<String, Integer> kinds(Trace trace) {
        SortedMap<String, Integer> counts = new TreeMap<>();
        for (List<String> events : trace.events().values()) {
            for (String event : events) {
                int at = event.indexOf("\"kind\":\"") + 8;
                counts.merge(event.substring(at, event.indexOf('"', at)), 1, Integer::sum);
            }
        }
        return counts;
    }
}
