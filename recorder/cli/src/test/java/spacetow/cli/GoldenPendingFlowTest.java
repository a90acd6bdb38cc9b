package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.golden.GoldenFixtures;
import spacetow.golden.GoldenRepo;

/**
 * The pending-golden loop as a user of snapshot tests expects it: a verify outside CI records
 * what differs as pending, review/accept/reject decide, CI writes nothing and fails on anything
 * pending, and bad input changes nothing. One position-correction pass more than level1-crash was
 * recorded with, set in the copy's manifest, stands in for a code change that moves it.
 */
class GoldenPendingFlowTest {
    static final Map<String, String> LOCAL = Map.of();
    static final Map<String, String> CI = Map.of("CI", "true");

    @TempDir
    Path dir;

    /** Stands in for a code change: the entry asks for a run its golden does not hold. */
    private void changeTheCode() throws IOException {
        GoldenFixtures.withManifestConfig(GoldenRepo.at(dir), GoldenFixtures.CHANGED_RUN);
    }

    /** Takes the change back: the entry's own configuration again. */
    private void undoTheChange() throws IOException {
        GoldenFixtures.withManifestConfig(GoldenRepo.at(dir), Map.of());
    }

    private GoldenCli golden(Map<String, String> environment, String... args) {
        String[] full = new String[args.length + 3];
        full[0] = "golden";
        System.arraycopy(args, 0, full, 1, args.length);
        full[args.length + 1] = "--root";
        full[args.length + 2] = dir.toString();
        return GoldenCli.run(environment, full);
    }

    private Path golden() {
        return dir.resolve("golden/level1-crash.mcap");
    }

    private Path pending() {
        return dir.resolve("golden/.pending/level1-crash.mcap");
    }

    /** Verifies level1-crash with the change in place, outside CI: it differs and is left pending. */
    private GoldenCli changeAndVerify() throws IOException {
        GoldenFixtures.copy(dir, "level1-crash");
        changeTheCode();
        GoldenCli r = golden(LOCAL, "verify");
        assertEquals(ExitCode.DIVERGED, r.code(), r.out() + r.err());
        return r;
    }

    @Test
    void aVerifyOutsideCiLeavesThePendingGoldenAndAcceptReplacesIt() throws IOException {
        changeAndVerify();
        byte[] before = Files.readAllBytes(GoldenFixtures.repo().goldenDir().resolve("level1-crash.mcap"));
        assertTrue(Files.isRegularFile(pending()), "the fresh recording is pending");
        assertArrayEquals(before, Files.readAllBytes(golden()), "verify never touches the golden itself");
        GoldenCli list = golden(LOCAL, "pending");
        assertEquals(ExitCode.OK, list.code(), list.err());
        assertTrue(list.out().startsWith("level1-crash  changed  both still running at update 452; first divergence: update"),
                list.out());
        byte[] fresh = Files.readAllBytes(pending());
        GoldenCli accept = golden(LOCAL, "accept", "golden/level1-crash.mcap");
        assertEquals(ExitCode.OK, accept.code(), accept.err());
        assertTrue(accept.out().contains("accepted level1-crash: golden/level1-crash.mcap replaced"), accept.out());
        assertArrayEquals(fresh, Files.readAllBytes(golden()));
        assertFalse(Files.exists(pending().getParent()), "nothing left pending");
        GoldenCli again = golden(LOCAL, "verify");
        assertEquals(ExitCode.OK, again.code(), again.out());
    }

    @Test
    void ciWritesNothingToGoldenAndFailsOnWhatIsPending() throws IOException {
        GoldenFixtures.copy(dir, "level1-crash");
        changeTheCode();
        GoldenCli ci = golden(CI, "verify");
        assertEquals(ExitCode.DIVERGED, ci.code());
        assertFalse(Files.exists(pending().getParent()), "CI writes nothing to golden/");
        assertTrue(Files.isRegularFile(dir.resolve("target/golden-actual/level1-crash.mcap")));
        assertTrue(ci.out().contains("would be pending (CI: nothing written to golden/): level1-crash"), ci.out());
        assertEquals(ExitCode.DIVERGED, golden(LOCAL, "verify").code());
        undoTheChange();
        GoldenCli unreviewed = golden(CI, "verify");
        assertEquals(ExitCode.DIVERGED, unreviewed.code(), unreviewed.out());
        assertTrue(unreviewed.out().contains("unreviewed pending goldens in golden/.pending/ (CI fails until they are"
                + " accepted or rejected): level1-crash"), unreviewed.out());
        GoldenCli refused = golden(CI, "accept", "--all");
        assertEquals(ExitCode.BAD_INPUT, refused.code());
        assertEquals("spacetow: golden accept refused: the CI environment variable is set (CI=true); goldens change only"
                + " on purpose, on a developer machine, after reviewing the diff", refused.err().strip());
        assertEquals(ExitCode.BAD_INPUT, golden(LOCAL, "reject", "--all", "--ci").code(), "--ci overrides the environment");
        GoldenCli notCi = golden(Map.of("CI", "false"), "reject", "--all");
        assertEquals(ExitCode.OK, notCi.code(), "CI=false is not CI: " + notCi.err());
        assertFalse(Files.exists(pending()));
        assertEquals(ExitCode.OK, golden(CI, "verify", "--no-ci").code());
    }

    @Test
    void rejectDropsThePendingRecordingAndKeepsTheGolden() throws IOException {
        changeAndVerify();
        byte[] before = Files.readAllBytes(golden());
        GoldenCli reject = golden(LOCAL, "reject", "level1-*");
        assertEquals(ExitCode.OK, reject.code(), reject.err());
        assertTrue(reject.out().contains("rejected level1-crash"), reject.out());
        assertFalse(Files.exists(pending()));
        assertArrayEquals(before, Files.readAllBytes(golden()));
        assertEquals("no pending goldens\n", golden(LOCAL, "pending").out());
    }

    @Test
    void reviewShowsTheStoryAndActsOnTheAnswers() throws IOException {
        changeAndVerify();
        GoldenCli review = GoldenCli.answering(LOCAL, "x\ns\n", "golden", "review", "--root", dir.toString());
        assertEquals(ExitCode.OK, review.code(), review.err());
        assertTrue(review.out().startsWith("=== 1/1 level1-crash\ntraces differ (exact mode)"), review.out());
        assertTrue(review.out().contains("outcome: both still running at update 452"), review.out());
        assertTrue(review.out().contains("first numeric divergence: update "), review.out());
        assertTrue(review.out().contains("plots:  target/golden-review/level1-crash/index.html"), review.out());
        assertTrue(Files.isRegularFile(dir.resolve("target/golden-review/level1-crash/index.html")));
        assertTrue(review.out().contains("answer a, r, s or q"), review.out());
        assertTrue(review.out().contains("skipped: still pending"), review.out());
        assertTrue(Files.exists(pending()));
        GoldenCli accept = GoldenCli.answering(LOCAL, "a\n", "golden", "review", "--root", dir.toString());
        assertTrue(accept.out().contains("golden review: 1 accepted, 0 rejected, 0 still pending"), accept.out());
        assertFalse(Files.exists(pending()));
        GoldenCli noTerminal = golden(LOCAL, "review");
        assertEquals(ExitCode.OK, noTerminal.code(), "nothing pending: nothing to ask");
    }

    @Test
    void reviewWithoutATerminalSaysWhatToUseInstead() throws IOException {
        changeAndVerify();
        GoldenCli r = golden(LOCAL, "review");
        assertEquals(ExitCode.BAD_INPUT, r.code());
        assertTrue(r.err().startsWith("spacetow: golden review needs a terminal; without one use golden accept"), r.err());
    }

    @Test
    void badInputIsOneLineAndChangesNothing() throws IOException {
        changeAndVerify();
        byte[] before = Files.readAllBytes(golden());
        GoldenCli unknown = golden(LOCAL, "accept", "level2-crash");
        assertEquals(ExitCode.BAD_INPUT, unknown.code());
        assertEquals("spacetow: golden accept level2-crash: no pending change of that name; pending: level1-crash\n",
                unknown.err());
        Files.write(pending(), new byte[] {1, 2, 3});
        GoldenCli damaged = golden(LOCAL, "accept", "--all");
        assertEquals(ExitCode.BAD_INPUT, damaged.code());
        assertEquals(1, damaged.err().lines().count(), damaged.err());
        assertTrue(damaged.err().startsWith("spacetow: golden/.pending/level1-crash.mcap is not a valid trace: "),
                damaged.err());
        assertArrayEquals(before, Files.readAllBytes(golden()), "nothing was accepted");
        assertEquals(ExitCode.BAD_INPUT, golden(LOCAL, "pending").code(), "the story of a damaged file cannot be told");
        assertEquals(ExitCode.OK, golden(LOCAL, "reject", "level1-crash").code(), "a damaged file can be rejected");
        Files.delete(dir.resolve("fixtures/inputs/level1-crash.txt"));
        undoTheChange();
        GoldenCli noScript = golden(LOCAL, "verify");
        assertEquals(ExitCode.BAD_INPUT, noScript.code());
        assertEquals("spacetow: level1/level1-crash: input script fixtures/inputs/level1-crash.txt: no such file\n",
                noScript.err());
        assertFalse(Files.exists(pending().getParent()), "nothing written");
    }

    @Test
    void addRecordsANewGoldenAsPendingAndAcceptListsItInTheManifest() throws IOException {
        GoldenFixtures.copy(dir, "level1-crash");
        Path manifest = dir.resolve("golden/manifest.json");
        String before = Files.readString(manifest);
        GoldenCli add = golden(LOCAL, "add", "level1-crash-again", "--level", "1", "--input",
                dir.resolve("fixtures/inputs/level1-crash.txt").toString(), "--covers", "the crash, once more");
        assertEquals(ExitCode.OK, add.code(), add.err());
        assertTrue(add.out().startsWith("recorded level1-crash-again as a pending new golden"
                + " golden/.pending/level1-crash-again.mcap: still running at update 452"), add.out());
        assertEquals(before, Files.readString(manifest), "the manifest lists accepted goldens only");
        assertTrue(golden(LOCAL, "pending").out().contains("level1-crash-again  new      new golden: still running"));
        assertEquals(ExitCode.BAD_INPUT, golden(LOCAL, "add", "level1-crash", "--level", "1", "--input",
                dir.resolve("fixtures/inputs/level1-crash.txt").toString()).code(), "the name is taken");
        assertEquals(ExitCode.BAD_INPUT, golden(LOCAL, "add", "elsewhere", "--level", "1", "--input",
                Files.createTempFile("script", ".txt").toString()).code(), "scripts live in the repository");
        GoldenCli accept = golden(LOCAL, "accept", "level1-crash-again");
        assertEquals(ExitCode.OK, accept.code(), accept.err());
        assertTrue(accept.out().contains("golden/level1-crash-again.mcap added to the manifest"), accept.out());
        GoldenRepo repo = GoldenRepo.at(dir);
        assertEquals("the crash, once more", repo.manifest().entry("level1-crash-again").covers());
        assertEquals("fixtures/inputs/level1-crash.txt", repo.manifest().entry("level1-crash-again").script());
        assertTrue(Files.readString(manifest).startsWith(before.substring(0, before.lastIndexOf('}', before.lastIndexOf(']')))),
                "the other entries are kept as they were");
        GoldenCli verify = golden(LOCAL, "verify");
        assertEquals(ExitCode.OK, verify.code(), verify.out());
        assertTrue(verify.out().contains("golden: 2 of 2 ok"), verify.out());
    }

    @Test
    void aListedGoldenWithNoFileIsRecordedAsNew() throws IOException {
        GoldenFixtures.copy(dir, "level1-crash");
        Files.delete(golden());
        GoldenCli r = golden(LOCAL, "verify");
        assertEquals(ExitCode.DIVERGED, r.code());
        assertTrue(r.out().contains("NEW: new golden, pending review as golden/.pending/level1-crash.mcap"), r.out());
        assertEquals(ExitCode.OK, golden(LOCAL, "accept", "level1-crash").code());
        assertEquals(ExitCode.OK, golden(LOCAL, "verify").code());
    }
}
