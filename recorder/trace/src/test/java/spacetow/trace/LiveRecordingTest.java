package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;

/** A level recorded while it is stepped holds what {@link Recorder} writes from the same frames. */
class LiveRecordingTest {
    @TempDir
    Path dir;

    @Test
    void streamedRecordingMatchesTheRecorderAndReplaysWithZeroDivergences() throws Exception {
        Path scriptFile = TraceFiles.script(1, "complete");
        InputScript script = TraceFiles.script(scriptFile);
        RunInfo run = Runs.level(1, "keyboard", TraceFiles.read(scriptFile), Map.of(), 3);
        Path recorded = dir.resolve("recorded.mcap");
        Recorder.record(run, script.frames(), script.size(), RecordingOptions.defaults(), recorded);

        RunInfo live = new RunInfo(run.kind(), run.sourceFile(), run.sourceText(), run.config(), run.seed(), "keyboard", "");
        Path streamed = dir.resolve("streamed.mcap");
        LiveRecording recording = LiveRecording.start(live, RecordingOptions.defaults(), streamed);
        assertEquals(1, partials("streamed.mcap").size(), "the file is written while playing");
        for (InputFrame frame : script.frames()) {
            recording.step(frame);
        }
        Optional<Recorder.Result> result = recording.finish();
        assertTrue(result.isPresent());
        assertEquals(List.of(), partials("streamed.mcap"));

        Trace expected = TraceReader.read(recorded);
        Trace actual = TraceReader.read(streamed);
        assertEquals(expected.updates(), actual.updates());
        assertEquals(expected.inputs(), actual.inputs());
        assertEquals(expected.events(), actual.events());
        assertEquals(expected.keyframes(), actual.keyframes());
        assertEquals(expected.states().size(), actual.states().size());
        for (long update : expected.states().keySet()) {
            assertEquals(expected.states().get(update).hash(), actual.states().get(update).hash(), "update " + update);
        }
        ReplayResult replay = new Replayer(actual).replay();
        assertTrue(replay.matches(), () -> "first divergence: " + replay.divergence());
    }

    @Test
    void theLastUpdateIsRecordedWhateverTheStateInterval() throws Exception {
        RunInfo run = Runs.level(1, "keyboard", "", Map.of(), 0);
        Path out = dir.resolve("sparse.mcap");
        LiveRecording recording = LiveRecording.start(run, RecordingOptions.defaults().withStateEvery(7), out);
        for (int i = 0; i < 30; i++) {
            recording.step(InputFrame.NONE.with(spacetow.input.Control.THRUST));
        }
        recording.finish();
        Trace trace = TraceReader.read(out);
        assertEquals(30, trace.updates());
        assertEquals(30L, trace.states().lastKey());
        assertTrue(new Replayer(trace).replay().matches());
    }

    @Test
    void nothingIsKeptWhenNoUpdateWasRecorded() throws Exception {
        Path out = dir.resolve("empty.mcap");
        LiveRecording recording = LiveRecording.start(Runs.level(2, "keyboard", "", Map.of(), 0),
                RecordingOptions.defaults(), out);
        assertTrue(recording.finish().isEmpty());
        assertFalse(Files.exists(out));
        assertEquals(List.of(), partials("empty.mcap"));
    }

    @Test
    void aLinkPlantedAtAPartialNameIsNeverWrittenThrough() throws Exception {
        Path target = Files.writeString(dir.resolve("precious.txt"), "keep me");
        Path out = dir.resolve("planted.mcap");
        Files.createSymbolicLink(dir.resolve("planted.mcap.partial"), target);
        LiveRecording recording = LiveRecording.start(Runs.level(1, "keyboard", "", Map.of(), 0),
                RecordingOptions.defaults(), out);
        List<Path> made = partials("planted.mcap");
        assertEquals(1, made.size(), "one partial file of its own: " + made);
        assertTrue(Files.isRegularFile(made.get(0), java.nio.file.LinkOption.NOFOLLOW_LINKS));
        for (int i = 0; i < 20; i++) {
            recording.step(InputFrame.NONE);
        }
        recording.finish();
        assertEquals("keep me", Files.readString(target));
        assertTrue(Files.isSymbolicLink(dir.resolve("planted.mcap.partial")), "the planted link is left alone");
        assertFalse(Files.isSymbolicLink(out));
        assertEquals(20, TraceReader.read(out).updates());
    }

    @Test
    void aRecordingHoldsItsFileAgainstAnotherWriterUntilItIsFinished() throws Exception {
        Path out = dir.resolve("held.mcap");
        LiveRecording recording = LiveRecording.start(Runs.level(1, "keyboard", "", Map.of(), 0),
                RecordingOptions.defaults(), out);
        for (int i = 0; i < 10; i++) {
            recording.step(InputFrame.NONE);
        }
        spacetow.files.OutputRefusedException refused = org.junit.jupiter.api.Assertions.assertThrows(
                spacetow.files.OutputRefusedException.class, () -> spacetow.files.OutputFile.claim(out, true, List.of()));
        assertEquals(spacetow.files.OutputRefusedException.Reason.IN_USE, refused.reason());
        assertTrue(refused.getMessage().startsWith(out + " is in use by another process (pid "), refused.getMessage());
        recording.finish();
        assertEquals(10, TraceReader.read(out).updates());
        try (spacetow.files.OutputFile again = spacetow.files.OutputFile.claim(out, true, List.of())) {
            assertEquals(out, again.target(), "released once finished");
        }
        try (java.util.stream.Stream<Path> left = Files.list(dir)) {
            assertEquals(List.of(out), left.toList(), "no partial or lock file is left");
        }
    }

    @Test
    void aRecordingThatFailsToStartReleasesItsFile() throws Exception {
        Path out = dir.resolve("scene.mcap");
        RunInfo level = Runs.level(1, "keyboard", "", Map.of(), 0);
        RunInfo scene = new RunInfo("scene", level.sourceFile(), level.sourceText(), level.config(), 0, "none", "");
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class,
                () -> LiveRecording.start(scene, RecordingOptions.defaults(), out));
        try (java.util.stream.Stream<Path> left = Files.list(dir)) {
            assertEquals(List.of(), left.toList(), "no partial or lock file is left");
        }
        spacetow.files.OutputFile.claim(out, true, List.of()).close();
    }

    /** The partial files beside {@code name} ({@code NAME.<unique>.partial}), in name order. */
    private List<Path> partials(String name) throws java.io.IOException {
        try (java.util.stream.Stream<Path> files = Files.list(dir)) {
            return files.filter(p -> p.getFileName().toString().matches(java.util.regex.Pattern.quote(name)
                    + "\\.[0-9a-f]{8}\\.partial")).sorted().toList();
        }
    }

    @Test
    void aRecordingStartedInTheMiddleOfPlayBeginsWithAKeyframeAndContinuesTheRunBitForBit() throws Exception {
        Path scriptFile = TraceFiles.script(1, "complete");
        InputScript script = TraceFiles.script(scriptFile);
        RunInfo run = Runs.level(1, "keyboard", "", Map.of(), 3);
        Path whole = dir.resolve("whole.mcap");
        Recorder.record(run, script.frames(), script.size(), RecordingOptions.defaults(), whole);
        int at = 321;
        spacetow.game.GameSession playing = TraceSessions.gameSession(run);
        for (int i = 0; i < at; i++) {
            playing.step(script.frames().get(i));
        }
        Path out = dir.resolve("from-here.mcap");
        LiveRecording recording = LiveRecording.startFrom(run, RecordingOptions.defaults(),
                spacetow.files.OutputFile.claim(out, false, List.of()), playing);
        for (int i = at; i < script.size(); i++) {
            recording.step(script.frames().get(i));
        }
        Recorder.Result result = recording.finish().orElseThrow();
        assertEquals(script.size() - at, result.updates());

        Trace expected = TraceReader.read(whole);
        Trace actual = TraceReader.read(out);
        assertEquals(at + 1, actual.firstUpdate());
        assertEquals(at, actual.keyframes().firstKey());
        assertEquals("", actual.run().parent().file());
        for (long k = at + 1; k <= expected.updates(); k++) {
            assertEquals(expected.states().get(k), actual.states().get(k), "update " + k);
        }
        ReplayResult replay = new Replayer(actual).replay();
        assertTrue(replay.matches(), () -> "first divergence: " + replay.divergence());
    }
}
