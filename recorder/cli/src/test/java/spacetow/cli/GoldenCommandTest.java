package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;
import spacetow.files.ExclusiveLock;
import spacetow.golden.GoldenFixtures;
import spacetow.golden.GoldenRepo;

class GoldenCommandTest {
    @TempDir
    Path dir;

    private static GoldenCli run(Map<String, String> environment, String... args) {
        return GoldenCli.run(environment, args);
    }

    private static GoldenCli run(String... args) {
        return GoldenCli.run(args);
    }

    @Test
    void verifyPrintsATableAndShardsSplitTheSuite() throws IOException {
        GoldenFixtures.copy(dir, "level1-crash", "level2-crash", "level3-crash");
        GoldenCli all = run("golden", "verify", "--root", dir.toString());
        assertEquals(ExitCode.OK, all.code(), all.out() + all.err());
        assertTrue(all.out().startsWith("GOLDEN"), all.out());
        assertTrue(all.out().contains("golden: 3 of 3 ok"), all.out());
        assertEquals("", all.err(), "no progress when not on a terminal");
        GoldenCli first = run("golden", "verify", "--root", dir.toString(), "--shard", "1/2");
        GoldenCli second = run("golden", "verify", "--root", dir.toString(), "--shard", "2/2");
        assertTrue(first.out().contains("level1/level1-crash") && first.out().contains("level3/level3-crash"), first.out());
        assertFalse(first.out().contains("level2/level2-crash"), first.out());
        assertTrue(second.out().contains("level2/level2-crash") && second.out().contains("golden: 1 of 1 ok (shard 2/2)"),
                second.out());
        GoldenCli level = run("golden", "verify", "--root", dir.toString(), "--level", "3");
        assertTrue(level.out().contains("golden: 1 of 1 ok"), level.out());
    }

    @Test
    void verifyFailsOnAMissingGoldenAndOnAFileNotInTheManifest() throws IOException {
        GoldenFixtures.copy(dir, "level1-crash", "level2-crash");
        Files.move(dir.resolve("golden/level2-crash.mcap"), dir.resolve("golden/renamed.mcap"));
        GoldenCli r = run("golden", "verify", "--root", dir.toString(), "--ci");
        assertEquals(ExitCode.DIVERGED, r.code(), r.out());
        assertTrue(r.out().contains("MISSING: golden golden/level2-crash.mcap is missing"), r.out());
        assertTrue(r.out().contains("golden/renamed.mcap is not in the manifest"), r.out());
        assertTrue(r.out().contains("golden: 1 of 2 ok, 1 file(s) not in the manifest"), r.out());
    }

    @Test
    void badSelectionsExitTwo() throws IOException {
        GoldenFixtures.copy(dir, "level1-crash");
        GoldenCli shard = run("golden", "verify", "--root", dir.toString(), "--shard", "3/2");
        assertEquals(ExitCode.BAD_INPUT, shard.code());
        assertTrue(shard.err().contains("--shard must be K/N with 1 <= K <= N, e.g. 2/3, but was '3/2'"), shard.err());
        GoldenCli only = run("golden", "verify", "--root", dir.toString(), "--only", "level9-crash");
        assertEquals(ExitCode.BAD_INPUT, only.code());
        assertTrue(only.err().contains("--only level9-crash: no golden has that name; goldens: level1-crash"),
                only.err());
        GoldenCli root = run("golden", "verify", "--root", dir.resolve("nowhere").toString());
        assertEquals(ExitCode.BAD_INPUT, root.code());
    }

    @Test
    void updateRefusesUnderCiAndOtherwiseSaysWhatChanged() throws IOException {
        GoldenFixtures.copy(dir, "level1-crash");
        byte[] before = Files.readAllBytes(dir.resolve("golden/level1-crash.mcap"));
        GoldenCli refused = run(Map.of("CI", "true"), "golden", "update", "--root", dir.toString());
        assertEquals(ExitCode.BAD_INPUT, refused.code());
        assertEquals(1, refused.err().lines().count(), refused.err());
        assertTrue(refused.err().contains("golden update refused: the CI environment variable is set (CI=true)"),
                refused.err());
        GoldenCli done = run("golden", "update", "--root", dir.toString(), "--only", "level1-crash");
        assertEquals(ExitCode.OK, done.code(), done.err());
        assertTrue(done.out().contains("level1/level1-crash: unchanged"), done.out());
        assertTrue(java.util.Arrays.equals(before, Files.readAllBytes(dir.resolve("golden/level1-crash.mcap"))));
    }

    /** The refusal with a real environment variable, in a separate process. */
    @Test
    void updateRefusesInAProcessWithCiSet() throws Exception {
        GoldenFixtures.copy(dir, "level1-crash");
        ProcessBuilder builder = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", System.getProperty("java.class.path"), "spacetow.cli.Main", "golden", "update", "--root",
                dir.toString()).redirectErrorStream(true);
        builder.environment().put("CI", "true");
        Process p = builder.start();
        String output = new String(p.getInputStream().readAllBytes());
        assertTrue(p.waitFor(60, TimeUnit.SECONDS));
        assertEquals(ExitCode.BAD_INPUT, p.exitValue(), output);
        assertTrue(output.contains("golden update refused"), output);
    }

    @Test
    void aSecondUpdateIsRefusedWhileOneHoldsGolden() throws IOException {
        GoldenRepo repo = GoldenFixtures.copy(dir, "level1-crash");
        try (ExclusiveLock held = repo.lock()) {
            GoldenCli second = run("golden", "update", "--root", dir.toString());
            assertEquals(ExitCode.BAD_INPUT, second.code(), second.out() + second.err());
            assertEquals("spacetow: golden/ is in use by another process (pid " + ProcessHandle.current().pid()
                    + "); try again when it has finished", second.err().strip());
        }
        GoldenCli after = run("golden", "update", "--root", dir.toString());
        assertEquals(ExitCode.OK, after.code(), after.err());
        assertTrue(repo.orphans().isEmpty(), "no lock file left: " + repo.orphans());
        assertFalse(Files.exists(repo.goldenDir().resolve(".lock")));
    }
}
