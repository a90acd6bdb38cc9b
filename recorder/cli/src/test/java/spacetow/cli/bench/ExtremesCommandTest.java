package spacetow.cli.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import org.junit.jupiter.api.Test;
import spacetow.cli.ExitCode;
import spacetow.cli.Main;

class ExtremesCommandTest {
    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int run(String... args) {
        return Main.run(new PrintWriter(out, true), new PrintWriter(err, true), args);
    }

    @Test
    void selectedExtremesPrintOneLinePerCaseAndASummary() {
        int code = run("bench", "extremes", "--only", "degenerate,nonfinite,stiff");
        assertEquals(ExitCode.OK, code, err.toString());
        String text = out.toString();
        assertTrue(text.contains("degenerate holds zero-length edge"), text);
        assertTrue(text.contains("update 1: body 1 field x became NaN"), text);
        assertTrue(text.contains("stiff      BREAKS k = 1.00e+07 on m = 0.00100, 2 sub-steps"), text);
        assertTrue(text.matches("(?s).*\\d+ cases hold, \\d+ break \\(documented limits: docs/stability.md\\)\\s*"), text);
    }

    @Test
    void markdownOutputIsATable() {
        int code = run("bench", "extremes", "--only", "degenerate", "--markdown");
        assertEquals(ExitCode.OK, code, err.toString());
        String[] lines = out.toString().split("\\R");
        assertEquals("| extreme | case | measured | figure | bound | verdict |", lines[0]);
        for (int i = 2; i < lines.length; i++) {
            assertTrue(lines[i].startsWith("| degenerate | ") && lines[i].endsWith(" | holds |"), lines[i]);
        }
    }

    @Test
    void unknownExtremeIsBadInputWithOneLine() {
        int code = run("bench", "extremes", "--only", "warp");
        assertEquals(ExitCode.BAD_INPUT, code);
        assertEquals("spacetow: --only: extreme must be one of mass, impact, speed, size, far, stiff, long, deltat, "
                + "degenerate, nonfinite but was 'warp'", err.toString().strip());
    }

    @Test
    void nonPositiveLongUpdatesIsBadInput() {
        int code = run("bench", "extremes", "--long-updates", "0");
        assertEquals(ExitCode.BAD_INPUT, code);
        assertEquals("spacetow: --long-updates must be >= 1 but was 0", err.toString().strip());
    }
}
