package spacetow.fuzz;

import java.nio.charset.StandardCharsets;
import java.util.List;
import spacetow.input.FormatException;
import spacetow.input.InputScript;

/**
 * The input-script parser: each case is parsed, and a script that parses must come back the same
 * from its canonical text. Documented rejection: {@link FormatException}.
 */
final class InputScriptTarget implements FuzzTarget {
    private static final String EXAMPLE = """
            # level 1: wait, then climb out of the start pad turning left
            50 none
            30 up+left        # 0.6 s of thrust while rotating anticlockwise
            1 tow
            \t200 NONE
            12 a+d+w+space+any\r
            3 right+thrust

            7 any
            """;

    @Override
    public String name() {
        return "input";
    }

    @Override
    public List<byte[]> corpus() {
        return List.of(EXAMPLE.getBytes(StandardCharsets.UTF_8));
    }

    @Override
    public boolean text() {
        return true;
    }

    @Override
    public void exercise(byte[] data) {
        InputScript script = InputScript.parse("fuzz.txt", new String(data, StandardCharsets.UTF_8));
        InputScript again = InputScript.parse("fuzz.txt", script.toText());
        if (!again.frames().equals(script.frames())) {
            throw new IllegalStateException("the canonical text of a parsed script gives other frames");
        }
    }

    @Override
    public boolean documented(Throwable failure) {
        return failure instanceof FormatException;
    }
}
