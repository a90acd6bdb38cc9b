package spacetow.golden;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.level.LevelCatalog;
import spacetow.mcap.Compression;

class GoldenManifestTest {
    /** The size budget stated in docs/golden.md. */
    static final long MAX_GOLDEN_BYTES = 2L * 1024 * 1024;
    static final long MAX_TOTAL_BYTES = 8L * 1024 * 1024;

    @TempDir
    Path dir;

    @Test
    void everyLevelHasACompletingACrashingAndALosingGolden() {
        GoldenManifest manifest = GoldenFixtures.repo().manifest();
        int levels = LevelCatalog.shipped().size();
        for (int level = 1; level <= levels; level++) {
            for (String kind : new String[] {"complete", "crash", "lose"}) {
                String script = "fixtures/inputs/level" + level + "-" + kind + ".txt";
                int found = 0;
                for (GoldenEntry e : manifest.entries()) {
                    found += e.level() == level && e.script().equals(script) ? 1 : 0;
                }
                assertTrue(found >= 1, "no golden of level " + level + " recorded from " + script);
            }
        }
    }

    @Test
    void goldensAreZstdCompressedAndWithinTheSizeBudget() throws IOException {
        GoldenRepo repo = GoldenFixtures.repo();
        assertEquals(Compression.ZSTD, repo.manifest().recording().compression());
        long total = 0;
        try (DirectoryStream<Path> files = Files.newDirectoryStream(repo.goldenDir())) {
            for (Path file : files) {
                long size = Files.size(file);
                total += size;
                if (file.toString().endsWith(".mcap")) {
                    assertTrue(size <= MAX_GOLDEN_BYTES, file + " is " + size + " bytes, over the budget of "
                            + MAX_GOLDEN_BYTES + " per golden (docs/golden.md)");
                }
            }
        }
        assertTrue(total <= MAX_TOTAL_BYTES, "golden/ holds " + total + " bytes, over the budget of " + MAX_TOTAL_BYTES
                + " (docs/golden.md)");
    }

    @Test
    void badManifestsAreRejectedNamingTheField() throws IOException {
        Files.createDirectories(dir.resolve("golden"));
        Path file = dir.resolve("golden/manifest.json");
        Files.writeString(file, "{\"version\": 1, \"recording\": {\"stateEvery\": 1, \"keyframeEvery\": 500,"
                + " \"compression\": \"zstd\", \"formatVersion\": 2}, \"entries\": [{\"trace\": \"a.mcap\", \"level\": 0, \"script\": \"s.txt\","
                + " \"covers\": \"x\"}]}");
        GoldenException e = assertThrows(GoldenException.class, () -> GoldenRepo.at(dir));
        assertTrue(e.getMessage().contains("entries[0]: level must be >= 1 but was 0"), e.getMessage());
        Files.writeString(file, "{\"version\": 2}");
        e = assertThrows(GoldenException.class, () -> GoldenRepo.at(dir));
        assertTrue(e.getMessage().contains("version must be 1 but was 2"), e.getMessage());
        Files.writeString(file, "{\"version\": 1, \"recording\": {\"stateEvery\": 1, \"keyframeEvery\": 500,"
                + " \"compression\": \"zstd\", \"formatVersion\": 2}, \"entries\": [{\"trace\": \"a.mcap\", \"level\": 1, \"script\": \"s.txt\","
                + " \"covers\": \"x\"}, {\"trace\": \"a.mcap\", \"level\": 1, \"script\": \"s.txt\", \"covers\": \"y\"}]}");
        e = assertThrows(GoldenException.class, () -> GoldenRepo.at(dir));
        assertTrue(e.getMessage().contains("entries[1].trace a.mcap is listed twice"), e.getMessage());
    }

    /**
     * The goldens are written whole, in one chunk of records (no wall-time flush, so their bytes
     * do not depend on the machine's speed) and without indexes: the smallest file the readers
     * still read in full (docs/trace-format.md, Size).
     */
    @Test
    void theGoldensRecordingOptionsAreReadAndABadOneIsRejected() throws IOException {
        spacetow.trace.RecordingOptions recording = GoldenFixtures.repo().manifest().recording();
        assertEquals(19, recording.compressionLevel());
        assertEquals(false, recording.indexed());
        assertEquals(16L << 20, recording.chunkBytes());
        assertEquals(3600.0, recording.flushSeconds());
        Files.createDirectories(dir.resolve("golden"));
        Path file = dir.resolve("golden/manifest.json");
        Files.writeString(file, "{\"version\": 1, \"recording\": {\"stateEvery\": 1, \"keyframeEvery\": 500,"
                + " \"compression\": \"zstd\", \"formatVersion\": 2, \"indexed\": \"no\"}, \"entries\": []}");
        GoldenException e = assertThrows(GoldenException.class, () -> GoldenRepo.at(dir));
        assertTrue(e.getMessage().contains("recording.indexed must be true or false but was \"no\""), e.getMessage());
    }
}
