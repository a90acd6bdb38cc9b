package spacetow.input;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** Each kind of mistake in an input script is reported with file, line, column, value and expectation. */
class InputScriptErrorTest {
    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', textBlock = """
            count not a number   | 'ten up'        | 2 | 1 | count must be a whole number of updates from 1 to 10000000 but was 'ten'
            negative count       | '-5 up'         | 2 | 1 | count must be a whole number of updates from 1 to 10000000 but was '-5'
            zero count           | '  0 up'        | 2 | 3 | count must be at least 1 but was 0
            count too large      | '99999999999 up'| 2 | 1 | count must be at most 10000000 but was 99999999999
            missing controls     | '12'            | 2 | 3 | missing controls after the count 12, expected 'none' or controls joined by '+' such as 'up+left'
            unknown control      | '5 up+jump'     | 2 | 6 | unknown control 'jump', expected one of left, right, up, tow, any (or none)
            duplicate control    | '5 up+w'        | 2 | 6 | control 'w' is listed twice in 'up+w'
            empty control        | '5 up++left'    | 2 | 6 | empty control name in 'up++left', expected a control name before and after each '+'
            trailing plus        | '5 up+'         | 2 | 6 | empty control name in 'up+', expected a control name before and after each '+'
            none combined        | '5 none+up'     | 2 | 3 | 'none' cannot be combined with other controls in 'none+up'
            space in controls    | '5 up left'     | 2 | 6 | unexpected 'left' after the controls, expected one word of controls joined by '+' (no spaces) or a # comment
            """)
    void mistakeIsLocated(String kind, String secondLine, int line, int column, String detail) {
        FormatException e = assertThrows(FormatException.class,
                () -> InputScript.parse("level1.txt", "10 none\n" + secondLine + "\n"));
        assertEquals(detail, e.detail(), kind);
        assertEquals(line, e.line(), kind);
        assertEquals(column, e.column(), kind);
        assertEquals("level1.txt:" + line + ":" + column + ": " + detail, e.getMessage());
    }

    @Test
    void scriptOverTheLimitIsRefusedBeforeItsFramesAreMade() {
        // 77 bytes declaring 50 000 001 updates: refused from the counts alone, with no frame list built.
        String text = "10000000 up\n".repeat(5) + "1 up\n" + "#".repeat(11) + "\n";
        assertEquals(77, text.length());
        FormatException e = assertThrows(FormatException.class, () -> InputScript.parse("long.txt", text));
        assertEquals("long.txt:6:1: script would be longer than 50000000 updates (this line brings it to 50000001)",
                e.getMessage());
    }

    @Test
    void longScriptIsHeldOneBytePerUpdate() {
        InputScript script = InputScript.parse("long.txt", "10000000 up+left\n10000000 none\n");
        assertEquals(20_000_000, script.size());
        assertEquals(InputFrame.NONE.with(Control.THRUST).with(Control.LEFT), script.frame(9_999_999));
        assertEquals(InputFrame.NONE, script.frame(10_000_000));
    }

    @Test
    void echoedWordIsCut() {
        FormatException e = assertThrows(FormatException.class,
                () -> InputScript.parse("x.txt", "5 up " + "z".repeat(10_000) + "\n"));
        String shown = e.getMessage().substring(0, Math.min(300, e.getMessage().length()));
        assertTrue(e.getMessage().length() < 300, shown);
        assertTrue(e.getMessage().contains("'" + "z".repeat(100) + "... (10000 characters)'"), shown);
    }
}
