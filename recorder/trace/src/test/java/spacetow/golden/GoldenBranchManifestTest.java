package spacetow.golden;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Manifest entries with a {@code branch}: read, written back, and each bad one refused in one line naming the entry. */
class GoldenBranchManifestTest {
    private static final String ROOT_ENTRY = "{\"trace\": \"a.mcap\", \"level\": 1, \"script\": \"s.txt\", \"covers\": \"x\"}";

    @TempDir
    Path dir;

    @Test
    void aBranchEntryIsReadAndWrittenBack() throws IOException {
        GoldenManifest manifest = read(ROOT_ENTRY + ", {\"trace\": \"b.mcap\", \"level\": 1, \"script\": \"t.txt\","
                + " \"branch\": {\"parent\": \"a\", \"at\": 700}, \"covers\": \"y\"}");
        GoldenEntry b = manifest.entry("b");
        assertEquals(new GoldenBranch("a", 700), b.branch());
        assertEquals("{\"trace\":\"b.mcap\",\"level\":1,\"script\":\"t.txt\",\"branch\":{\"parent\":\"a\",\"at\":700},"
                + "\"covers\":\"y\"}", GoldenManifest.entryJson(b));
    }

    @Test
    void aMissingParentIsRefused() {
        assertEquals(manifest() + ": entries[1] (b): branch.parent c is not a golden of the manifest, expected one of:"
                + " a, b", refused(ROOT_ENTRY + ", " + branch("b", "c", 1)));
    }

    @Test
    void aCycleIsRefused() {
        assertEquals(manifest() + ": entries[1] (b): branch.parent makes a cycle b -> c -> b, expected the parents to"
                + " lead back to a golden recorded from the start",
                refused(ROOT_ENTRY + ", " + branch("b", "c", 1) + ", " + branch("c", "b", 1)));
    }

    @Test
    void aBranchOnAnotherLevelThanItsParentIsRefused() {
        assertEquals(manifest() + ": entries[1] (b): level 2 but its parent a is of level 1, expected the same (a"
                + " branch runs on its parent's level)", refused(ROOT_ENTRY + ", " + branch("b", "a", 2)));
    }

    @Test
    void aBranchWithItsOwnConfigurationOrSeedIsRefused() {
        assertEquals(manifest() + ": entries[1].seed: a branch runs with its parent's seed, so it has no seed of its own"
                + " but was given 7", refused(ROOT_ENTRY + ", " + branch("b", "a", 1).replace("}}", "}, \"seed\": 7}")));
        assertEquals(manifest() + ": entries[1]: a branch runs with its parent's configuration, so it has no config of"
                + " its own but was given {iterations=25}", refused(ROOT_ENTRY + ", "
                + branch("b", "a", 1).replace("}}", "}, \"config\": {\"iterations\": \"25\"}}")));
    }

    @Test
    void aBadBranchObjectIsRefused() {
        assertEquals(manifest() + ": entries[1]: branch.at must be an update >= 1 but was 0",
                refused(ROOT_ENTRY + ", " + branch("b", "a", 1).replace("\"at\": 500", "\"at\": 0")));
        assertEquals(manifest() + ": entries[1].branch.at is missing",
                refused(ROOT_ENTRY + ", " + branch("b", "a", 1).replace(", \"at\": 500", "")));
    }

    private static String branch(String name, String parent, int level) {
        return "{\"trace\": \"" + name + ".mcap\", \"level\": " + level + ", \"script\": \"t.txt\", \"covers\": \"y\","
                + " \"branch\": {\"parent\": \"" + parent + "\", \"at\": 500}}";
    }

    private Path manifest() {
        return dir.resolve("golden").resolve(GoldenRepo.MANIFEST);
    }

    private GoldenManifest read(String entries) throws IOException {
        Files.createDirectories(dir.resolve("golden"));
        Files.writeString(manifest(), "{\"version\": 1, \"recording\": {\"stateEvery\": 1, \"keyframeEvery\": 500,"
                + " \"compression\": \"zstd\", \"formatVersion\": 2}, \"entries\": [" + entries + "]}");
        return GoldenManifest.read(manifest());
    }

    private String refused(String entries) {
        return assertThrows(GoldenException.class, () -> read(entries)).getMessage();
    }
}
