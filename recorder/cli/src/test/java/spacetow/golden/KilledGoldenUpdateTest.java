package spacetow.golden;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The real thing: a {@code golden update} process killed while it records. It runs the whole CLI
 * in a child JVM, so it lives with the CLI's tests.
 */
class KilledGoldenUpdateTest {
    @TempDir
    Path dir;

    @Test
    void aKilledUpdateProcessLeavesTheOldGoldenIntact() throws Exception {
        GoldenRepo repo = GoldenFixtures.copy(dir, "level3-lose");
        GoldenEntry entry = repo.manifest().entry("level3-lose");
        byte[] old = Files.readAllBytes(repo.golden(entry));
        String fresh = entry.trace() + GoldenUpdater.NEW_SUFFIX;
        // the child reads the manifest: there the entry asks for a run its golden does not hold
        GoldenFixtures.withManifestConfig(repo, GoldenFixtures.CHANGED_RUN);
        List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", System.getProperty("java.class.path"),
                "spacetow.cli.Main", "golden", "update", "--root", dir.toString()));
        ProcessBuilder builder = new ProcessBuilder(command).redirectErrorStream(true)
                .redirectOutput(dir.resolve("update.log").toFile());
        builder.environment().remove("CI");
        Process process = builder.start();
        try {
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
            while (!partialExists(repo.goldenDir(), fresh) && process.isAlive() && System.nanoTime() < deadline) {
                Thread.sleep(5);
            }
            assertTrue(partialExists(repo.goldenDir(), fresh), "the update never started writing: "
                    + Files.readString(dir.resolve("update.log")));
            process.destroyForcibly();
            process.waitFor(30, TimeUnit.SECONDS);
        } finally {
            process.destroyForcibly();
        }
        GoldenFixtures.withManifestConfig(repo, entry.config());
        assertArrayEquals(old, Files.readAllBytes(repo.golden(entry)), "the golden was touched by the killed update");
        assertTrue(new GoldenVerifier(repo).verify(entry).ok());
        assertFalse(repo.orphans().isEmpty(), "the leftover is visible to verification");
        assertEquals(GoldenUpdater.Change.UNCHANGED, new GoldenUpdater(repo).update(entry).change());
        assertTrue(repo.orphans().isEmpty(), "the next update cleans up: " + repo.orphans());
    }

    /** Whether the update is writing {@code fresh}: a {@code FRESH.<unique>.partial} file exists. */
    private static boolean partialExists(Path goldenDir, String fresh) throws IOException {
        try (DirectoryStream<Path> partials = Files.newDirectoryStream(goldenDir, fresh + ".*.partial")) {
            return partials.iterator().hasNext();
        }
    }
}
