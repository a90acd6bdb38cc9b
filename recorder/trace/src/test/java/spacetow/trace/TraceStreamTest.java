package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import spacetow.input.InputScript;
import spacetow.mcap.ReadOptions;
import spacetow.trace.diff.DiffJson;
import spacetow.trace.diff.DiffOptions;
import spacetow.trace.diff.DiffReport;
import spacetow.trace.diff.DiffText;
import spacetow.trace.diff.Tolerance;
import spacetow.trace.diff.TraceDiff;

/**
 * A trace walked one chunk at a time ({@link TraceStream}) is the trace read whole: every update
 * holds the same input, state, events, keyframe and contacts, a replay walking it gives the same
 * result, and a diff of two walked traces the same report, for both formats, goldens written as
 * one chunk, branched traces, traces with contacts and sparse states, a trace cut short (inputs
 * and events past its last state) and a trace that diverges.
 */
class TraceStreamTest {
    @TempDir
    static Path dir;

    private static List<Path> traces;

    static List<Path> traces() throws IOException {
        if (traces != null) {
            return traces;
        }
        List<Path> files = new ArrayList<>();
        Path v1 = dir.resolve("pendulum-v1.mcap");
        Recorder.record(TraceFiles.pendulum(), List.of(), 300,
                RecordingOptions.defaults().withFormatVersion(TraceFormat.VERSION_1).withKeyframeEvery(50), v1);
        Path contacts = dir.resolve("pendulum-contacts.mcap");
        Recorder.record(TraceFiles.pendulum(), List.of(), 120, RecordingOptions.defaults().withContacts(true)
                .withStateEvery(7), contacts);
        Path pendulum = dir.resolve("pendulum.mcap");
        Recorder.record(TraceFiles.pendulum(), List.of(), 300, RecordingOptions.defaults().withContacts(true), pendulum);
        Path divergent = dir.resolve("pendulum-divergent.mcap");
        DivergentTraces.pendulum(divergent, 300);
        InputScript script = TraceFiles.script(TraceFiles.script(1, "crash"));
        Path crashV1 = dir.resolve("level1-crash-v1.mcap");
        Recorder.record(Runs.level(1, "level1-crash.txt", TraceFiles.read(TraceFiles.script(1, "crash")), Map.of(),
                Runs.DEFAULT_SEED), script.frames(), script.size(),
                RecordingOptions.defaults().withFormatVersion(TraceFormat.VERSION_1), crashV1);
        Path cut = dir.resolve("level1-crash-cut.mcap");
        CutShortTraceTest.copyCut(TraceFiles.root().resolve("golden/level1-crash.mcap"), cut,
                Runs.level(1, "level1-crash.txt", TraceFiles.read(TraceFiles.script(1, "crash")), Map.of(),
                        Runs.DEFAULT_SEED).config().deltaT());
        files.addAll(List.of(v1, contacts, pendulum, divergent, crashV1, cut));
        try (Stream<Path> golden = Files.list(TraceFiles.root().resolve("golden"))) {
            files.addAll(golden.filter(p -> p.toString().endsWith(".mcap")).sorted().toList());
        }
        traces = files;
        return files;
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("traces")
    void everyUpdateWalkedHoldsWhatTheWholeReadHolds(Path file) throws IOException {
        Trace whole = TraceReader.read(file);
        try (TraceStream stream = TraceReader.stream(file, ReadOptions.defaults())) {
            assertEquals(whole.run(), stream.run());
            assertEquals(whole.runMetadata(), stream.runMetadata());
            assertEquals(whole.environment(), stream.environment());
            assertEquals(whole.stateEvery(), stream.stateEvery());
            long k = 0;
            for (; stream.has(k); k++) {
                assertEquals(whole.input(k), stream.input(k), "input of update " + k);
                assertEquals(whole.state(k), stream.state(k), "state of update " + k);
                assertEquals(whole.events(k), stream.events(k), "events of update " + k);
                assertEquals(whole.keyframe(k), stream.keyframe(k), "keyframe of update " + k);
                assertEquals(whole.contacts(k), stream.contacts(k), "contacts of update " + k);
                stream.release(k);
            }
            assertEquals(whole.updates() + 1, k, "walked to the last update");
            assertEquals(whole.updates(), stream.updates());
            assertEquals(whole.inputsPastEnd(), stream.inputsPastEnd());
            assertEquals(whole.lastHeld(), stream.lastHeld());
        }
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("traces")
    void aReplayWalkingTheTraceGivesTheWholeReadsResult(Path file) throws IOException {
        ReplayResult whole = new Replayer(TraceReader.read(file)).replay();
        try (TraceStream stream = TraceReader.stream(file, ReadOptions.defaults())) {
            ReplayResult walked = Replayer.walking(stream).replay(stream.firstUpdate(), update -> {
            });
            assertEquals(whole.divergence(), walked.divergence());
            assertEquals(whole.firstCompared(), walked.firstCompared());
            assertEquals(whole.lastUpdate(), walked.lastUpdate());
            assertEquals(whole.resumedFrom(), walked.resumedFrom());
            assertEquals(whole.statesCompared(), walked.statesCompared());
            assertEquals(whole.hashNote(), walked.hashNote());
            assertEquals(0, walked.hashes().length, "a walking replay keeps no hash per update");
            assertEquals(TraceReader.read(file).updates(), stream.updates(), "known after a divergence too");
        }
    }

    @Test
    void theDivergentTraceDivergesWhenWalked() throws IOException {
        Path divergent = traces().get(3);
        try (TraceStream stream = TraceReader.stream(divergent, ReadOptions.defaults())) {
            assertNotNull(Replayer.walking(stream).replay(1, update -> {
            }).divergence());
        }
    }

    static Stream<Arguments> pairs() throws IOException {
        List<Path> all = traces();
        Path golden = TraceFiles.root().resolve("golden");
        List<Arguments> pairs = new ArrayList<>();
        for (Path file : all) {
            pairs.add(Arguments.of(file, file));
        }
        pairs.add(Arguments.of(all.get(2), all.get(3)));
        pairs.add(Arguments.of(all.get(1), all.get(2)));
        pairs.add(Arguments.of(all.get(0), all.get(2)));
        pairs.add(Arguments.of(golden.resolve("level1-complete.mcap"), golden.resolve("level1-crash.mcap")));
        pairs.add(Arguments.of(golden.resolve("level1-complete.mcap"), golden.resolve("level1-complete-drop.mcap")));
        pairs.add(Arguments.of(golden.resolve("level1-complete-drop.mcap"), golden.resolve("level1-complete.mcap")));
        pairs.add(Arguments.of(golden.resolve("level1-crash.mcap"), all.get(4)));
        pairs.add(Arguments.of(golden.resolve("level1-crash.mcap"), all.get(5)));
        pairs.add(Arguments.of(all.get(5), golden.resolve("level1-crash.mcap")));
        pairs.add(Arguments.of(golden.resolve("level1-crash.mcap"), golden.resolve("level1-crash-coarse.mcap")));
        pairs.add(Arguments.of(golden.resolve("level2-lose.mcap"), golden.resolve("level2-complete.mcap")));
        return pairs.stream();
    }

    @ParameterizedTest(name = "{0} {1}")
    @MethodSource("pairs")
    void aDiffOfWalkedTracesReportsWhatTheWholeReadsDiffReports(Path a, Path b) throws IOException {
        for (DiffOptions options : List.of(DiffOptions.strictExact(),
                DiffOptions.of(Tolerance.uniform(1e-9, 0), false, List.of()))) {
            DiffReport whole = TraceDiff.compare(TraceReader.read(a), TraceReader.read(b), options, "A", "B");
            try (TraceStream sa = TraceReader.stream(a, ReadOptions.defaults());
                    TraceStream sb = TraceReader.stream(b, ReadOptions.defaults())) {
                DiffReport walked = TraceDiff.compare(sa, sb, options, "A", "B");
                assertEquals(DiffText.render(whole), DiffText.render(walked));
                assertEquals(DiffJson.render(whole), DiffJson.render(walked));
                assertEquals(whole.errors(), walked.errors(), "error curve");
            }
        }
    }
}
