package spacetow.input;

import java.util.List;

/**
 * Writes frames as an input script: consecutive equal frames become one run-length line, controls
 * in a fixed order (left, right, up, tow, any), so that writing the frames a script parses to
 * gives back the same canonical text, and parsing written text gives back the same frames.
 */
public final class InputScriptWriter {
    private InputScriptWriter() {
    }

    /** The canonical script text for {@code frames} (empty text for no frames). */
    public static String write(List<InputFrame> frames) {
        StringBuilder sb = new StringBuilder();
        int i = 0;
        while (i < frames.size()) {
            InputFrame frame = frames.get(i);
            int run = 1;
            while (i + run < frames.size() && frames.get(i + run).equals(frame)
                    && run < InputScriptParser.MAX_RUN) {
                run++;
            }
            sb.append(run).append(' ').append(controls(frame)).append('\n');
            i += run;
        }
        return sb.toString();
    }

    /** "none", or the held controls joined by '+'. */
    public static String controls(InputFrame frame) {
        StringBuilder sb = new StringBuilder();
        for (Control c : Control.values()) {
            if (frame.holds(c)) {
                if (sb.length() > 0) {
                    sb.append('+');
                }
                sb.append(c.scriptName());
            }
        }
        return sb.length() == 0 ? "none" : sb.toString();
    }
}
