package spacetow.golden;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.util.HexFormat;
import java.util.List;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.mcap.Compression;
import spacetow.trace.Trace;
import spacetow.trace.TraceReader;

/**
 * A golden that branches from another (level1-complete-drop continues level1-complete from update
 * 1000): verified from the parent's stored trace, unaffected by the parent being written again
 * with other recording options, reported when the parent's run up to the branch changes, and
 * recorded after its parent.
 */
class GoldenBranchTest {
    private static final String PARENT = "level1-complete";
    private static final String BRANCH = "level1-complete-drop";

    @TempDir
    Path dir;

    private GoldenRepo repo;

    @BeforeEach
    void copy() throws IOException {
        repo = GoldenFixtures.copy(dir, PARENT, BRANCH);
    }

    @Test
    void theBranchVerifiesFromItsParentsStoredState() {
        GoldenEntry branch = repo.manifest().entry(BRANCH);
        assertEquals(new GoldenBranch(PARENT, 1000), branch.branch());
        GoldenResult result = new GoldenVerifier(repo).verify(branch);
        assertTrue(result.ok(), result.details());
        assertEquals(1451, result.updates());
    }

    @Test
    void reEncodingTheParentDoesNotBreakTheBranch() throws Exception {
        Path parent = repo.golden(repo.manifest().entry(PARENT));
        String before = sha256(parent);
        GoldenRecording.of(repo, repo.manifest().entry(PARENT)).record(repo, parent,
                repo.manifest().recording().withCompression(Compression.LZ4));
        String after = sha256(parent);
        assertNotEquals(before, after, "the parent's bytes changed");
        Trace stored = TraceReader.read(repo.golden(repo.manifest().entry(BRANCH)));
        assertEquals(before, stored.run().parent().sha256(), "the branch names the parent file it was made from");
        GoldenResult result = new GoldenVerifier(repo).verify(repo.manifest().entry(BRANCH));
        assertTrue(result.ok(), result.details());
    }

    private static String sha256(Path file) throws Exception {
        return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(Files.readAllBytes(file)));
    }

    @Test
    void aParentWhoseRunChangedBeforeTheBranchIsReported() throws IOException {
        GoldenEntry parent = repo.manifest().entry(PARENT);
        Path script = repo.root().resolve(parent.script());
        // One more update of drifting left at the start: the parent's whole run, and its state at 1000, change.
        Files.writeString(script, Files.readString(script).replaceFirst("(?m)^8 left$", "9 left"));
        assertEquals(GoldenUpdater.Change.CHANGED, new GoldenUpdater(repo).update(parent).change());
        GoldenResult result = new GoldenVerifier(repo).verify(repo.manifest().entry(BRANCH));
        assertEquals(GoldenResult.Status.DIVERGED, result.status());
        assertTrue(result.summary().startsWith("its parent changed: the state hash of golden/level1-complete.mcap at"
                + " update 1000 is now "), result.summary());
        assertTrue(result.summary().contains(", the branch was recorded from "), result.summary());
    }

    @Test
    void anUpdateRecordsTheBranchAfterItsParentAndWithIt() throws IOException {
        GoldenManifest manifest = repo.manifest();
        GoldenEntry parent = manifest.entry(PARENT);
        GoldenEntry branch = manifest.entry(BRANCH);
        assertEquals(List.of(parent, branch), GoldenOrder.withBranches(manifest, List.of(parent)));
        assertEquals(List.of(parent, branch), GoldenOrder.parentsFirst(manifest, List.of(branch, parent)));
        assertEquals(List.of(branch), GoldenOrder.withBranches(manifest, List.of(branch)));
        assertEquals(List.of(PARENT, BRANCH), repo.pending().acceptOrder(List.of(BRANCH, PARENT)));
        assertEquals(GoldenUpdater.Change.UNCHANGED, new GoldenUpdater(repo).update(branch).change());
    }
}
