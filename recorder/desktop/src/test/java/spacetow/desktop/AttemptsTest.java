package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.files.OutputFile;
import spacetow.files.OutputRefusedException;
import spacetow.input.Control;
import spacetow.input.InputFrame;
import spacetow.trace.Replayer;
import spacetow.trace.Trace;
import spacetow.trace.TraceReader;

class AttemptsTest {
    @TempDir
    Path dir;

    /** Level 2's text under another name, as a player's own level file would be. */
    private static String levelFileText() throws IOException {
        try (InputStream in = AttemptsTest.class.getResourceAsStream("/spacetow/levels/level2.json")) {
            return new String(in.readAllBytes(), StandardCharsets.UTF_8).replace("Level 2: The Dogleg", "My Cave");
        }
    }

    @Test
    void aLevelFileIsOfferedAfterTheShippedLevelsWithBestRunsOfItsOwn() throws IOException {
        List<PlayableLevel> levels = Attempts.unrecorded(0).withLevelFile("level1.json", levelFileText()).choices();
        assertEquals(Attempts.levels() + 1, levels.size());
        assertEquals("Level 1: The Pit", levels.get(0).level().title());
        PlayableLevel file = levels.get(levels.size() - 1);
        assertEquals("My Cave", file.level().title());
        assertEquals("file:level1", file.bestRunId(), "a file named level1.json keeps apart from the shipped level 1");
        assertEquals("level file level1.json", file.label());
    }

    @Test
    void anAttemptAtTheLevelFileIsRecordedWithItsTextAndReplaysExactly() throws Exception {
        Path out = dir.resolve("cave.mcap");
        Attempts attempts = Attempts.recordedTo(out, 0).withLevelFile("cave.json", levelFileText());
        Attempt attempt = attempts.start(Attempts.levels() + 1, false);
        assertEquals("My Cave", attempt.session().level().title());
        for (int i = 0; i < 60; i++) {
            attempt.step(InputFrame.NONE.with(i < 20 ? Control.THRUST : Control.LEFT));
        }
        attempts.finish(attempt);
        assertTrue(attempts.report().get(0).startsWith("recorded 60 updates of level file cave.json to "),
                attempts.report().toString());
        Trace trace = TraceReader.read(out);
        assertEquals("cave.json", trace.run().sourceFile());
        assertEquals(levelFileText(), trace.run().sourceText());
        assertTrue(new Replayer(trace).replay().matches());
    }

    @Test
    void everyAttemptHoldsItsFileAgainstAnotherWriterWhileItIsPlayed() throws Exception {
        Path out = dir.resolve("run.mcap");
        try (OutputFile claimed = OutputFile.claim(out, false, List.of())) {
            Attempts attempts = Attempts.recordedTo(claimed, false, List.of(), 0);
            Attempt first = attempts.start(1, false);
            play(first, 10);
            assertInUse(out);
            attempts.finish(first);
            Attempt second = attempts.start(1, false);
            play(second, 10);
            assertInUse(dir.resolve("run-2.mcap"));
            attempts.finish(second);
            assertFalse(attempts.refused());
            assertEquals(2, attempts.report().size(), attempts.report().toString());
        }
        assertEquals(10, TraceReader.read(dir.resolve("run-2.mcap")).updates());
        assertEquals(List.of(dir.resolve("run-2.mcap"), out), files(), "no partial or lock file is left");
    }

    @Test
    void anAttemptWhoseFileAnotherProcessWritesIsPlayedUnrecordedAndSaysWhy() throws Exception {
        Path out = dir.resolve("run.mcap");
        Path second = dir.resolve("run-2.mcap");
        try (OutputFile claimed = OutputFile.claim(out, false, List.of());
                OutputFile other = OutputFile.claim(second, true, List.of())) {
            Attempts attempts = Attempts.recordedTo(claimed, false, List.of(), 0);
            attempts.finish(attempts.start(1, false));
            Attempt refused = attempts.start(1, false);
            assertFalse(refused.isRecorded());
            play(refused, 10);
            attempts.finish(refused);
            assertTrue(attempts.refused());
            String line = attempts.report().get(attempts.report().size() - 1);
            assertTrue(line.startsWith("not recorded: an attempt at level 1: " + second
                    + " is in use by another process (pid "), line);
        }
        assertFalse(Files.exists(second));
    }

    @Test
    void aLaterAttemptDoesNotReplaceAnExistingFileUnlessAskedTo() throws Exception {
        Path out = dir.resolve("run.mcap");
        Path second = Files.writeString(dir.resolve("run-2.mcap"), "an earlier game's");
        try (OutputFile claimed = OutputFile.claim(out, false, List.of())) {
            Attempts attempts = Attempts.recordedTo(claimed, false, List.of(), 0);
            attempts.finish(attempts.start(1, false));
            Attempt refused = attempts.start(1, false);
            assertFalse(refused.isRecorded());
            assertTrue(attempts.report().get(1).endsWith(second + " already exists"), attempts.report().toString());
        }
        assertEquals("an earlier game's", Files.readString(second));
    }

    @Test
    void aRecordingStartedInTheMiddleOfPlayHoldsItsFile() throws Exception {
        Attempts attempts = Attempts.unrecorded(0, dir);
        Attempt attempt = attempts.start(1, false);
        play(attempt, 30);
        Path file = attempts.recordFromHere(attempt);
        play(attempt, 10);
        assertInUse(file);
        attempts.finish(attempt);
        assertTrue(attempts.report().get(0).startsWith("recorded 10 updates of level 1 to " + file), attempts.report().toString());
        assertEquals(31, TraceReader.read(file).firstUpdate());
        assertEquals(List.of(file), files());
    }

    @Test
    void aRecordingFromTheMiddleOfPlayIsRefusedANameAnotherProcessWrites() throws Exception {
        Attempts attempts = Attempts.unrecorded(0, dir);
        Attempt attempt = attempts.start(1, false);
        play(attempt, 30);
        try (OutputFile other = OutputFile.claim(dir.resolve("level1-from-30.mcap"), true, List.of())) {
            OutputRefusedException e = assertThrows(OutputRefusedException.class, () -> attempts.recordFromHere(attempt));
            assertEquals(OutputRefusedException.Reason.IN_USE, e.reason());
        }
        assertFalse(attempt.isRecorded());
    }

    private static void play(Attempt attempt, int updates) {
        for (int i = 0; i < updates; i++) {
            attempt.step(InputFrame.NONE.with(Control.THRUST));
        }
    }

    /** Another writer of {@code file} is refused, as another process would be. */
    private static void assertInUse(Path file) {
        OutputRefusedException e = assertThrows(OutputRefusedException.class, () -> OutputFile.claim(file, true, List.of()));
        assertEquals(OutputRefusedException.Reason.IN_USE, e.reason(), e.getMessage());
        assertTrue(e.getMessage().startsWith(file + " is in use by another process (pid "), e.getMessage());
    }

    private List<Path> files() throws IOException {
        try (Stream<Path> all = Files.list(dir)) {
            return all.sorted().toList();
        }
    }
}
