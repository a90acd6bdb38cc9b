package spacetow.golden;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.channels.SeekableByteChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.mcap.McapDoctor;

/**
 * An update of every golden that is interrupted part-way (the second replacement fails): the
 * golden replaced before the interruption is the whole new recording, every later golden is byte
 * for byte the old one, each passes the MCAP doctor, and no temporary file is left.
 */
class InterruptedUpdateTest {
    private static final String[] NAMES = {"level1-crash", "level2-crash", "level3-crash"};

    @TempDir
    Path dir;

    @Test
    void anUpdateOfEveryGoldenInterruptedPartWayLeavesEachGoldenWhole() throws IOException {
        GoldenRepo repo = GoldenFixtures.copy(dir, NAMES);
        List<GoldenEntry> entries = repo.manifest().entries();
        assertEquals(NAMES.length, entries.size());
        List<byte[]> old = new ArrayList<>();
        for (GoldenEntry entry : entries) {
            old.add(Files.readAllBytes(repo.golden(entry)));
        }
        int[] replacements = new int[1];
        GoldenUpdater updater = new GoldenUpdater(repo, () -> {
            if (++replacements[0] == 2) {
                throw new IllegalStateException("interrupted");
            }
        });
        GoldenEntry first = GoldenFixtures.withConfig(entries.get(0), GoldenFixtures.CHANGED_RUN);
        GoldenEntry second = GoldenFixtures.withConfig(entries.get(1), GoldenFixtures.CHANGED_RUN);
        assertEquals(GoldenUpdater.Change.CHANGED, updater.update(first).change());
        assertThrows(IllegalStateException.class, () -> updater.update(second));
        assertTrue(new GoldenVerifier(repo).verify(first).ok(), "the replaced golden is the new recording");
        assertFalse(java.util.Arrays.equals(old.get(0), Files.readAllBytes(repo.golden(entries.get(0)))));
        for (int i = 1; i < entries.size(); i++) {
            assertArrayEquals(old.get(i), Files.readAllBytes(repo.golden(entries.get(i))), entries.get(i).trace());
        }
        for (GoldenEntry entry : entries) {
            try (SeekableByteChannel in = Files.newByteChannel(repo.golden(entry))) {
                assertEquals(List.of(), McapDoctor.check(in).problems(), entry.trace());
            }
        }
        assertTrue(repo.orphans().isEmpty(), "no temporary file is left: " + repo.orphans());
    }
}
