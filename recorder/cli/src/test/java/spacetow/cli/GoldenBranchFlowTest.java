package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import spacetow.golden.GoldenFixtures;

/**
 * A branched golden through the pending loop: when its parent's run changes before the branch's
 * update, verify flags the parent only (the branch still matches the stored parent), accepting
 * the parent (with golden accept or golden review) verifies the branch again against it and
 * leaves the branch pending, and accepting that makes the suite pass again. A branch accepted in
 * the same command as its parent is recorded again from the accepted parent, after it.
 */
class GoldenBranchFlowTest {
    @TempDir
    Path dir;

    private GoldenCli golden(String... args) {
        String[] full = new String[args.length + 3];
        full[0] = "golden";
        System.arraycopy(args, 0, full, 1, args.length);
        full[args.length + 1] = "--root";
        full[args.length + 2] = dir.toString();
        return GoldenCli.run(Map.of(), full);
    }

    private static final String PARENT = "level1-complete";
    private static final String BRANCH = "level1-complete-drop";

    /** The parent decided alone, by {@code golden accept NAME} or by answering a in {@code golden review NAME}. */
    static Stream<Arguments> parentAlone() {
        return Stream.of(Arguments.of("accept", null), Arguments.of("review", "a\n"));
    }

    /** Both decided in one command: {@code golden accept --all}, or {@code golden review} answering a twice. */
    static Stream<Arguments> bothAtOnce() {
        return Stream.of(Arguments.of("accept", "--all", null), Arguments.of("review", null, "a\na\n"));
    }

    private GoldenCli decide(String command, String argument, String answers) {
        List<String> args = new ArrayList<>(List.of("golden", command));
        if (argument != null) {
            args.add(argument);
        }
        args.addAll(List.of("--root", dir.toString()));
        return GoldenCli.answering(Map.of(), answers, args.toArray(new String[0]));
    }

    /**
     * The parent, its branch and the {@code others} copied; then one more update of drifting left
     * at the parent's start: its run, and its state at the branch's update, change.
     */
    private void changeParentRun(String... others) throws IOException {
        List<String> names = new ArrayList<>(List.of(PARENT, BRANCH));
        names.addAll(List.of(others));
        GoldenFixtures.copy(dir, names.toArray(new String[0]));
        change("fixtures/inputs/level1-complete.txt", "8 left", "9 left");
    }

    @ParameterizedTest(name = "golden {0}")
    @MethodSource("parentAlone")
    void acceptingAChangedParentLeavesItsBranchPendingForReview(String command, String answers) throws IOException {
        changeParentRun();

        GoldenCli verify = golden("verify");
        assertEquals(ExitCode.DIVERGED, verify.code(), verify.out() + verify.err());
        assertTrue(verify.out().contains("golden: 1 of 2 ok"), verify.out());

        GoldenCli accept = decide(command, PARENT, answers);
        assertEquals(ExitCode.OK, accept.code(), accept.err());
        assertTrue(accept.out().contains("accepted level1-complete: golden/level1-complete.mcap replaced"), accept.out());
        assertTrue(accept.out().contains("level1-complete-drop, a branch of it, verified again: its parent changed: the"
                + " state hash of golden/level1-complete.mcap at update 1000 is now "), accept.out());
        assertTrue(accept.out().contains("; pending for review as golden/.pending/level1-complete-drop.mcap"),
                accept.out());

        GoldenCli branch = golden("accept", "level1-complete-drop");
        assertEquals(ExitCode.OK, branch.code(), branch.err());
        GoldenCli again = golden("verify");
        assertEquals(ExitCode.OK, again.code(), again.out() + again.err());
        assertTrue(again.out().contains("level1/level1-complete-drop  451 (1001..1451)"), again.out());
    }

    @ParameterizedTest(name = "golden {0}")
    @MethodSource("bothAtOnce")
    void aBranchAcceptedWithItsParentIsRecordedAfterItAndVerifies(String command, String argument, String answers)
            throws IOException {
        changeParentRun();
        change("fixtures/inputs/branches/level1-complete-drop.txt", "400 none", "401 none");
        GoldenCli verify = golden("verify");
        assertEquals(ExitCode.DIVERGED, verify.code(), verify.out() + verify.err());
        assertTrue(verify.out().contains("golden: 0 of 2 ok"), verify.out());

        GoldenCli both = decide(command, argument, answers);
        assertEquals(ExitCode.OK, both.code(), both.out() + both.err());
        String out = both.out();
        int parent = out.indexOf("accepted level1-complete: golden/level1-complete.mcap replaced");
        int branch = out.indexOf("accepted level1-complete-drop: golden/level1-complete-drop.mcap replaced"
                + " (recorded again from the accepted level1-complete first)");
        assertTrue(parent >= 0 && branch > parent, "the parent first, then the branch recorded again: " + out);
        assertTrue(!out.contains("verified again"), "nothing left to verify again: " + out);

        GoldenCli again = golden("verify");
        assertEquals(ExitCode.OK, again.code(), again.out() + again.err());
        assertTrue(again.out().contains("golden: 2 of 2 ok"), again.out());
    }

    @Test
    void aReviewThatQuitsBeforeReachingTheBranchVerifiesItAgain() throws IOException {
        changeParentRun("level1-crash");
        change("fixtures/inputs/level1-crash.txt", "400 none", "401 none");
        change("fixtures/inputs/branches/level1-complete-drop.txt", "400 none", "401 none");
        assertEquals(ExitCode.DIVERGED, golden("verify").code());

        // The walk: level1-complete (accepted), level1-crash (quit there), level1-complete-drop (not reached).
        GoldenCli review = decide("review", null, "a\nq\n");
        assertEquals(ExitCode.OK, review.code(), review.out() + review.err());
        assertTrue(review.out().contains("=== 2/3 level1-crash"), review.out());
        assertTrue(!review.out().contains("=== 3/3"), review.out());
        assertTrue(review.out().contains("level1-complete-drop, a branch of level1-complete, verified again: "),
                review.out());
        assertTrue(review.out().contains("; pending for review as golden/.pending/level1-complete-drop.mcap"),
                review.out());

        GoldenCli accept = golden("accept", "--all");
        assertEquals(ExitCode.OK, accept.code(), accept.out() + accept.err());
        assertEquals(ExitCode.OK, golden("verify").code(), "the branch left pending was recorded from the accepted parent");
    }

    private void change(String script, String line, String to) throws IOException {
        Path file = dir.resolve(script);
        Files.writeString(file, Files.readString(file).replaceFirst("(?m)^" + line + "$", to));
    }
}
