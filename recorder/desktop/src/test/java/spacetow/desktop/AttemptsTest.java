package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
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
}
