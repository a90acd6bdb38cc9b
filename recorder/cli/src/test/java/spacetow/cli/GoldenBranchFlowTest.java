package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.golden.GoldenFixtures;

/**
 * A branched golden through the pending loop: when its parent's run changes before the branch's
 * update, verify flags the parent only (the branch still matches the stored parent), accepting
 * the parent verifies the branch again against it and leaves the branch pending, and accepting
 * that makes the suite pass again.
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

    @Test
    void acceptingAChangedParentLeavesItsBranchPendingForReview() throws IOException {
        GoldenFixtures.copy(dir, "level1-complete", "level1-complete-drop");
        Path script = dir.resolve("fixtures/inputs/level1-complete.txt");
        Files.writeString(script, Files.readString(script).replaceFirst("(?m)^8 left$", "9 left"));

        GoldenCli verify = golden("verify");
        assertEquals(ExitCode.DIVERGED, verify.code(), verify.out() + verify.err());
        assertTrue(verify.out().contains("golden: 1 of 2 ok"), verify.out());

        GoldenCli accept = golden("accept", "level1-complete");
        assertEquals(ExitCode.OK, accept.code(), accept.err());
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
}
