package spacetow.golden;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.io.TempDir;
import spacetow.files.ExclusiveLock;

/**
 * Accepting an added golden changes two files, its trace and the manifest, in one step
 * ({@link AcceptJournal}): interrupted at any step, the next command that takes the lock on
 * golden/ leaves either nothing changed (before the commit point, the pending golden still there to
 * accept) or the whole accept done (after it: trace and manifest entry both in place), never one
 * without the other, and no journal behind.
 */
class InterruptedAcceptTest {
    @TempDir
    Path dir;

    @ParameterizedTest(name = "interrupted after: {0}")
    @ValueSource(strings = {"staged", "committed", "trace replaced", "manifest replaced"})
    void anAcceptInterruptedAtAnyStepIsUndoneOrFinishedWhole(String step) throws IOException {
        GoldenRepo repo = GoldenFixtures.copy(dir, "level1-crash");
        GoldenEntry crash = repo.manifest().entries().get(0);
        GoldenEntry added = new GoldenEntry("level1-crash-again.mcap", crash.level(), crash.script(), crash.config(),
                crash.seed(), "the same crash, added");
        repo.pending().add(added);
        String manifestBefore = Files.readString(repo.goldenDir().resolve(GoldenRepo.MANIFEST));

        assertThrows(IllegalStateException.class, () -> repo.pending().accept("level1-crash-again", reached -> {
            if (reached.equals(step)) {
                throw new IllegalStateException("killed after " + step);
            }
        }));
        try (ExclusiveLock lock = repo.lock()) {
            assertNotNull(lock);
        }

        GoldenRepo after = GoldenRepo.at(repo.root());
        boolean committed = !step.equals("staged");
        Path trace = after.goldenDir().resolve("level1-crash-again.mcap");
        if (committed) {
            assertNotNull(after.manifest().entry("level1-crash-again"), "the entry joined the manifest");
            assertTrue(Files.isRegularFile(trace), "and its trace is in golden/");
            assertTrue(new GoldenVerifier(after).verify(after.manifest().entry("level1-crash-again")).ok());
            assertEquals(List.of(), after.pending().names(), "nothing is left pending");
        } else {
            assertEquals(manifestBefore, Files.readString(after.goldenDir().resolve(GoldenRepo.MANIFEST)));
            assertNull(after.manifest().entry("level1-crash-again"), "the manifest is unchanged");
            assertFalse(Files.exists(trace), "no trace joined golden/");
            assertEquals(List.of("level1-crash-again"), after.pending().names(), "the change is still pending");
            after.pending().accept("level1-crash-again");
            assertNotNull(GoldenRepo.at(repo.root()).manifest().entry("level1-crash-again"), "and accepts later");
        }
        assertEquals(List.of(), GoldenRepo.at(repo.root()).orphans(), "no journal or temporary file is left");
        assertFalse(Files.exists(after.pending().dir()), "the pending folder is gone");
    }
}
