package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class BestRunsTest {
    @TempDir
    Path dir;

    @Test
    void aFasterRunReplacesTheBestAndSurvivesReopening() throws Exception {
        Path file = dir.resolve("spacetow").resolve(BestRuns.FILE_NAME);
        BestRuns runs = BestRuns.open(file);
        assertEquals(Optional.empty(), runs.best("level1"));
        assertTrue(runs.offer("level1", new BestRuns.Run(2000, 40.0, 30.0)));
        assertFalse(runs.offer("level1", new BestRuns.Run(2100, 42.0, 10.0)), "slower is not better");
        assertTrue(runs.offer("level1", new BestRuns.Run(2000, 40.0, 20.0)), "as fast with less fuel is better");
        assertTrue(runs.offer("level1", new BestRuns.Run(1800, 36.0, 50.0)));
        assertNull(runs.takeProblem());

        BestRuns reopened = BestRuns.open(file);
        assertEquals(Optional.of(new BestRuns.Run(1800, 36.0, 50.0)), reopened.best("level1"));
        try (Stream<Path> files = Files.list(file.getParent())) {
            assertEquals(1, files.count(), "no temporary file is left beside it");
        }
    }

    @Test
    void aDamagedFileIsReportedOnceAndReplaced() throws Exception {
        Path file = dir.resolve(BestRuns.FILE_NAME);
        Files.writeString(file, "{\"format\": 1, \"levels\": {\"level1\": {\"upd", StandardCharsets.UTF_8);
        BestRuns runs = BestRuns.open(file);
        String problem = runs.takeProblem();
        assertTrue(problem != null && problem.startsWith(file + " is damaged ("), problem);
        assertNull(runs.takeProblem(), "reported once");
        assertEquals(Optional.empty(), runs.best("level1"));

        assertTrue(runs.offer("level2", new BestRuns.Run(900, 18.0, 5.0)));
        BestRuns reopened = BestRuns.open(file);
        assertNull(reopened.takeProblem(), "the damaged file was replaced");
        assertEquals(Optional.of(new BestRuns.Run(900, 18.0, 5.0)), reopened.best("level2"));
    }

    @Test
    void aFileOfTheWrongShapeCountsAsDamaged() throws Exception {
        Path file = dir.resolve(BestRuns.FILE_NAME);
        Files.writeString(file, "{\"format\": 1, \"levels\": {\"level1\": {\"updates\": 0, \"seconds\": 1, \"fuel\": 1}}}",
                StandardCharsets.UTF_8);
        String problem = BestRuns.open(file).takeProblem();
        assertTrue(problem != null && problem.contains("updates >= 1"), problem);
    }
}
