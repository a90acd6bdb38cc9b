package spacetow.golden;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.trace.TraceReader;
import spacetow.trace.diff.Tolerance;
import spacetow.trace.diff.TraceDiff;

class GoldenUpdaterTest {
    @TempDir
    Path dir;

    @Test
    void refusedWhenCiIsOnButNotWhenItIsEmptyZeroOrFalse() {
        for (String value : new String[] {"true", "1", "yes"}) {
            GoldenException e = assertThrows(GoldenException.class, () -> GoldenUpdater.refuseUnderCi(Map.of("CI", value)));
            assertTrue(e.getMessage().startsWith("golden update refused: the CI environment variable is set (CI=" + value),
                    e.getMessage());
        }
        GoldenUpdater.refuseUnderCi(Map.of());
        for (String value : new String[] {"", "0", "false", "FALSE"}) {
            GoldenUpdater.refuseUnderCi(Map.of("CI", value));
        }
        assertThrows(GoldenException.class, () -> GoldenUpdater.refuseUnderCi(true, Map.of(), "golden accept"));
        GoldenUpdater.refuseUnderCi(false, Map.of("CI", "true"), "golden accept");
    }

    @Test
    void anUnchangedGoldenIsLeftUntouchedAndAMissingOneIsRecorded() throws IOException {
        GoldenRepo repo = GoldenFixtures.copy(dir, "level3-crash");
        GoldenEntry entry = repo.manifest().entry("level3-crash");
        Path golden = repo.golden(entry);
        FileTime before = FileTime.fromMillis(1_000_000_000L);
        Files.setLastModifiedTime(golden, before);
        assertEquals(GoldenUpdater.Change.UNCHANGED, new GoldenUpdater(repo).update(entry).change());
        assertEquals(before, Files.getLastModifiedTime(golden), "an unchanged golden is not rewritten");
        Path old = Files.copy(golden, dir.resolve("old.mcap"));
        Files.delete(golden);
        assertEquals(GoldenUpdater.Change.NEW, new GoldenUpdater(repo).update(entry).change());
        assertTrue(new GoldenVerifier(repo).verify(entry).ok());
        assertTrue(repo.orphans().isEmpty(), "no temporary file is left: " + repo.orphans());
        // Chunks close by wall time too, so the bytes may differ; the recorded run may not.
        assertTrue(TraceDiff.compare(TraceReader.read(old), TraceReader.read(golden), Tolerance.exact(), "old", "new")
                .same());
    }

    /**
     * The manifest's recording options changed (here: indexes written again) but not the run: a
     * plain update keeps the golden, a re-encoding update rewrites it, every message unchanged.
     */
    @Test
    void reEncodingRewritesAGoldenWhoseRunIsUnchangedWithTheManifestsRecordingOptions() throws IOException {
        GoldenRepo repo = GoldenFixtures.copy(dir, "level3-crash");
        Path manifest = repo.goldenDir().resolve(GoldenRepo.MANIFEST);
        Files.writeString(manifest, Files.readString(manifest).replace("\"indexed\" : false", "\"indexed\" : true"));
        repo = GoldenRepo.at(dir);
        assertTrue(repo.manifest().recording().indexed());
        GoldenEntry entry = repo.manifest().entry("level3-crash");
        Path golden = repo.golden(entry);
        Path old = Files.copy(golden, dir.resolve("old.mcap"));
        assertEquals(GoldenUpdater.Change.UNCHANGED, new GoldenUpdater(repo).update(entry).change());
        GoldenUpdater.Outcome outcome = new GoldenUpdater(repo, true).update(entry);
        assertEquals(GoldenUpdater.Change.REENCODED, outcome.change());
        assertEquals(Files.size(old), outcome.before());
        assertEquals(Files.size(golden), outcome.after());
        assertTrue(outcome.after() > outcome.before(), "message and chunk indexes take room");
        assertTrue(TraceDiff.compare(TraceReader.read(old), TraceReader.read(golden), Tolerance.exact(), "old", "new")
                .same());
        assertTrue(new GoldenVerifier(repo).verify(entry).ok());
    }

    @Test
    void aChangedGoldenIsReplacedAndTheChangeReported() throws IOException {
        GoldenRepo repo = GoldenFixtures.copy(dir, "level3-crash");
        GoldenEntry entry = repo.manifest().entry("level3-crash");
        GoldenUpdater.Outcome outcome = new GoldenUpdater(repo).update(GoldenFixtures.withConfig(entry,
                GoldenFixtures.CHANGED_RUN));
        assertEquals(GoldenUpdater.Change.CHANGED, outcome.change());
        assertFalse(outcome.report().same());
        assertFalse(new GoldenVerifier(repo).verify(entry).ok(), "the golden now holds the changed behaviour");
        assertEquals(GoldenUpdater.Change.CHANGED, new GoldenUpdater(repo).update(entry).change());
        assertTrue(new GoldenVerifier(repo).verify(entry).ok());
    }

    @Test
    void anUpdateInterruptedBeforeTheRenameLeavesTheOldGoldenIntact() throws IOException {
        GoldenRepo repo = GoldenFixtures.copy(dir, "level3-crash");
        GoldenEntry entry = repo.manifest().entry("level3-crash");
        byte[] old = Files.readAllBytes(repo.golden(entry));
        GoldenUpdater interrupted = new GoldenUpdater(repo, () -> {
            throw new IllegalStateException("interrupted");
        });
        GoldenEntry changed = GoldenFixtures.withConfig(entry, GoldenFixtures.CHANGED_RUN);
        assertThrows(IllegalStateException.class, () -> interrupted.update(changed));
        assertArrayEquals(old, Files.readAllBytes(repo.golden(entry)));
        assertTrue(new GoldenVerifier(repo).verify(entry).ok());
        assertTrue(repo.orphans().isEmpty(), "the temporary file is removed: " + repo.orphans());
    }
}
