package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static spacetow.cli.CliRun.assertRejected;
import static spacetow.cli.CliRun.run;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code record --from-trace T --at N} and {@code --contacts} through the CLI: a branch records,
 * replays, verifies and describes itself; every bad combination is one line and exit 2 with no
 * output left behind.
 */
class BranchCommandTest {
    @TempDir
    static Path dir;

    private static Path parent;

    private static String repo(String relative) {
        return Path.of(System.getProperty("spacetow.repo.root", "..")).resolve(relative).toString();
    }

    private static final String CRASH = repo("fixtures/inputs/level1-crash.txt");

    @BeforeAll
    static void recordParent() {
        parent = dir.resolve("parent.mcap");
        CliRun r = run("record", "--level", "1", "--input", repo("fixtures/inputs/level1-complete.txt"), "--out",
                parent.toString());
        assertEquals(ExitCode.OK, r.code(), r.err());
    }

    @Test
    void aBranchRecordsReplaysAndNamesItsParent() {
        Path out = dir.resolve("branch.mcap");
        CliRun r = run("record", "--from-trace", parent.toString(), "--at", "700", "--input", CRASH, "--out",
                out.toString(), "--contacts");
        assertEquals(ExitCode.OK, r.code(), r.err());
        assertTrue(r.out().startsWith("recorded level1: 452 updates"), r.out());
        CliRun replay = run("replay", out.toString());
        assertEquals(ExitCode.OK, replay.code(), replay.err());
        assertTrue(replay.out().contains("updates 701..1152, resumed at keyframe 700"), replay.out());
        assertEquals(ExitCode.OK, run("verify", out.toString()).code());
        CliRun info = run("info", out.toString());
        assertTrue(info.out().contains("branched from: parent.mcap (sha256 "), info.out());
        assertTrue(info.out().contains(") at update 700"), info.out());
        CliRun diff = run("diff", parent.toString(), out.toString());
        assertEquals(ExitCode.DIVERGED, diff.code(), diff.err());
        assertTrue(diff.out().contains("update 701"), diff.out());
    }

    @Test
    void anUpdateBeyondTheTraceIsBadInput() {
        Path out = dir.resolve("beyond.mcap");
        assertRejected(out, "spacetow: " + parent + ": --at must be an update from 1 to 1889 (the trace's length)"
                + " but was 5000", "record", "--from-trace", parent.toString(), "--at", "5000", "--input", CRASH, "--out",
                out.toString());
    }

    @Test
    void aFileThatIsNotATraceIsBadInput() throws IOException {
        Path notTrace = dir.resolve("not-a-trace.mcap");
        Files.writeString(notTrace, "hello");
        Path out = dir.resolve("x.mcap");
        CliRun r = run("record", "--from-trace", notTrace.toString(), "--at", "10", "--input", CRASH, "--out",
                out.toString());
        assertEquals(ExitCode.BAD_INPUT, r.code(), r.err());
        assertTrue(r.err().contains(notTrace + ": not a readable MCAP file"), r.err());
        assertEquals(1, r.err().strip().lines().count(), r.err());
        assertTrue(!Files.exists(out));
    }

    @Test
    void theBranchTakesItsLevelAndConfigurationFromTheTrace() {
        Path out = dir.resolve("level.mcap");
        assertRejected(out, "spacetow: --from-trace continues " + parent + " with its own level, configuration"
                + " and seed; leave out --level, --level-file, --config, --preset and --seed", "record", "--from-trace",
                parent.toString(), "--at", "10", "--level", "1", "--input", CRASH, "--out", out.toString());
        assertRejected(out, "spacetow: --from-trace needs --at N: the update of " + parent + " to continue from",
                "record", "--from-trace", parent.toString(), "--input", CRASH, "--out", out.toString());
        assertRejected(out, "spacetow: --at needs --from-trace: the trace whose run continues from update 10",
                "record", "--level", "1", "--at", "10", "--input", CRASH, "--out", out.toString());
    }

    @Test
    void contactsNeedFormatTwo() {
        Path out = dir.resolve("v1.mcap");
        assertRejected(out, "spacetow: contacts are recorded only in trace format 2 but the format asked for is 1",
                "sim", repo("fixtures/scenes/pendulum.json"), "--updates", "10", "--out", out.toString(), "--contacts",
                "--format-version", "1");
    }
}
