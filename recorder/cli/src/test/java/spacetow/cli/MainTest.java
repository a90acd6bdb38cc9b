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
}
