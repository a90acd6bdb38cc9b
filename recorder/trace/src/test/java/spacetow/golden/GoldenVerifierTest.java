package spacetow.golden;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.trace.diff.Difference;

class GoldenVerifierTest {
    @TempDir
    Path dir;

    /**
     * A change in how contacts are corrected (one more position pass than the golden was recorded
     * with) must fail the suite at the first contact that needs correcting, named with its update,
     * body and field.
     */
    @Test
    void aChangeInContactCorrectionFailsWithTheFirstDivergentUpdateNamed() throws IOException {
        GoldenRepo repo = GoldenFixtures.copy(dir, "level1-crash");
        GoldenEntry entry = repo.manifest().entry("level1-crash");
        GoldenResult result = new GoldenVerifier(repo).verify(GoldenFixtures.withConfig(entry, GoldenFixtures.CHANGED_RUN));
        assertEquals(GoldenResult.Status.DIVERGED, result.status(), result.details());
        Difference first = result.report().first();
        assertEquals(Difference.Kind.VALUE, first.kind());
        assertTrue(first.update() > 1, "only contact correction changed, so the first updates still match");
        assertTrue(result.details().contains("first numeric divergence: update " + first.update() + " (t = "), result.details());
        assertTrue(result.details().contains("body " + first.body() + ", field " + first.field()), result.details());
        assertTrue(result.details().contains("reproduce: ./spacetow golden verify --only level1-crash"), result.details());
        assertTrue(Files.isRegularFile(repo.actual(entry)), "the fresh trace is kept for review");
        // As recorded, the same golden verifies again, and the review copy is cleared.
        GoldenResult again = new GoldenVerifier(repo).verify(entry);
        assertTrue(again.ok(), again.details());
        assertTrue(!Files.exists(repo.actual(entry)));
    }

    @Test
    void aMissingGoldenFails() throws IOException {
        GoldenRepo repo = GoldenFixtures.copy(dir, "level2-crash");
        GoldenEntry entry = repo.manifest().entry("level2-crash");
        Files.delete(repo.golden(entry));
        GoldenResult result = new GoldenVerifier(repo).verify(entry);
        assertEquals(GoldenResult.Status.MISSING, result.status());
        assertTrue(result.details().contains("golden update --only level2-crash"), result.details());
    }

    @Test
    void filesTheManifestDoesNotListAreReported() throws IOException {
        GoldenRepo repo = GoldenFixtures.copy(dir, "level2-crash");
        Files.writeString(repo.goldenDir().resolve("stray.mcap"), "x");
        Files.writeString(repo.goldenDir().resolve("level2-crash.mcap.new.partial"), "x");
        assertEquals(List.of("level2-crash.mcap.new.partial", "stray.mcap"), repo.orphans());
    }

    @Test
    void aScriptChangedSinceRecordingFailsOnItsMetadataAndInputs() throws IOException {
        GoldenRepo repo = GoldenFixtures.copy(dir, "level2-crash");
        GoldenEntry entry = repo.manifest().entry("level2-crash");
        Path script = repo.script(entry);
        Files.writeString(script, Files.readString(script).replaceFirst("(?m)^1 up", "1 none\n1 up"));
        GoldenResult result = new GoldenVerifier(repo).verify(entry);
        assertEquals(GoldenResult.Status.DIVERGED, result.status(), result.details());
        assertTrue(result.details().contains("metadata input_sha256"), result.details());
    }

    @Test
    void aDamagedGoldenIsReportedNotThrown() throws IOException {
        GoldenRepo repo = GoldenFixtures.copy(dir, "level2-crash");
        GoldenEntry entry = repo.manifest().entry("level2-crash");
        Files.write(repo.golden(entry), new byte[] {1, 2, 3});
        GoldenResult result = new GoldenVerifier(repo).verify(entry);
        assertEquals(GoldenResult.Status.BROKEN, result.status());
        assertTrue(result.summary().startsWith("golden/level2-crash.mcap is not a readable trace"), result.summary());
    }
}
