package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import org.junit.jupiter.api.Test;

class MainTest {
    @Test
    void helpExitsZeroAndNamesTheTool() {
        StringWriter out = new StringWriter();
        int code = Main.run(new PrintWriter(out, true), new PrintWriter(new StringWriter(), true), "--help");
        assertEquals(ExitCode.OK, code);
        assertTrue(out.toString().contains("spacetow"), out.toString());
    }

    @Test
    void unknownOptionIsBadInputWithOneLineMessage() {
        StringWriter err = new StringWriter();
        int code = Main.run(new PrintWriter(new StringWriter(), true), new PrintWriter(err, true), "--no-such-option");
        assertEquals(ExitCode.BAD_INPUT, code);
        assertTrue(err.toString().startsWith("spacetow: Unknown option"), err.toString());
    }

    /** Arguments are user content too: one of 100 000 characters does not make the error a flood. */
    @Test
    void aHugeBadArgumentIsEchoedCut() {
        String huge = "x".repeat(100_000);
        for (String[] args : new String[][] {{"record", "--level", "1", "--input", "a.txt", "--out", "a.mcap", "--" + huge},
                {"record", "--level", huge}, {"render", "t.mcap", "--update", "1", "-o", "f.png", "--width", huge}}) {
            StringWriter err = new StringWriter();
            int code = Main.run(new PrintWriter(new StringWriter(), true), new PrintWriter(err, true), args);
            assertEquals(ExitCode.BAD_INPUT, code, err.toString());
            assertEquals(1, err.toString().strip().lines().count(), "one line");
            assertTrue(err.toString().length() < 1200, err.toString().length() + " characters");
            assertTrue(err.toString().contains(" characters)"), err.toString());
        }
    }
}
