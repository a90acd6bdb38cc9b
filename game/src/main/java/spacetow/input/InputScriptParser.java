package spacetow.input;

import java.util.ArrayList;
import java.util.List;

/**
 * Reads the run-length input script format ({@code docs/input-format.md}): each non-blank line is
 * {@code COUNT CONTROLS}, where CONTROLS is {@code none} or control names joined by {@code +};
 * {@code #} starts a comment that runs to the end of the line. Every mistake is reported as a
 * {@link FormatException} naming the file, line, column, the offending text and what was expected.
 */
final class InputScriptParser {
    /** Longest run on one line: 10^7 updates is 55 hours at 50 updates per second. */
    static final int MAX_RUN = 10_000_000;
    /** Longest script; keeps the frame list well inside memory. */
    static final int MAX_FRAMES = 50_000_000;

    private final String file;
    private final String text;
    /** The script as runs (count, frame bits), one per line: the limit is checked on their sum before any frame is made. */
    private int[] counts = new int[16];
    private byte[] runBits = new byte[16];
    private int runs;
    private long total;

    InputScriptParser(String file, String text) {
        this.file = file;
        this.text = text;
    }

    List<InputFrame> parse() {
        // A byte-order mark, as some editors write, is not part of the first line.
        String body = text.startsWith("\uFEFF") ? text.substring(1) : text;
        String[] lines = body.split("\r?\n", -1);
        for (int i = 0; i < lines.length; i++) {
            parseLine(i + 1, lines[i]);
        }
        return new FrameList(counts, runBits, runs, (int) total);
    }

    private void parseLine(int lineNumber, String line) {
        int hash = line.indexOf('#');
        String content = hash >= 0 ? line.substring(0, hash) : line;
        List<Token> words = Token.split(content);
        if (words.isEmpty()) {
            return;
        }
        Token countWord = words.get(0);
        int count = parseCount(lineNumber, countWord);
        if (words.size() == 1) {
            throw error(lineNumber, countWord.end() + 1, "missing controls after the count " + countWord.text()
                    + ", expected 'none' or controls joined by '+' such as 'up+left'");
        }
        if (words.size() > 2) {
            Token extra = words.get(2);
            throw error(lineNumber, extra.start() + 1, "unexpected " + Echo.quote(extra.text())
                    + " after the controls, expected one word of controls joined by '+' (no spaces) or a # comment");
        }
        InputFrame frame = parseControls(lineNumber, words.get(1));
        if (total + count > MAX_FRAMES) {
            throw error(lineNumber, countWord.start() + 1, "script would be longer than " + MAX_FRAMES
                    + " updates (this line brings it to " + (total + count) + ")");
        }
        if (runs == counts.length) {
            counts = java.util.Arrays.copyOf(counts, 2 * runs);
            runBits = java.util.Arrays.copyOf(runBits, 2 * runs);
        }
        counts[runs] = count;
        runBits[runs++] = (byte) frame.bits();
        total += count;
    }

    private int parseCount(int lineNumber, Token word) {
        String s = word.text();
        for (int i = 0; i < s.length(); i++) {
            if (s.charAt(i) < '0' || s.charAt(i) > '9') {
                throw error(lineNumber, word.start() + 1, "count must be a whole number of updates from 1 to "
                        + MAX_RUN + " but was " + Echo.quote(s));
            }
        }
        if (s.length() > 9 || Integer.parseInt(s) > MAX_RUN) {
            throw error(lineNumber, word.start() + 1, "count must be at most " + MAX_RUN + " but was " + Echo.cut(s));
        }
        int count = Integer.parseInt(s);
        if (count == 0) {
            throw error(lineNumber, word.start() + 1, "count must be at least 1 but was " + s);
        }
        return count;
    }

    private InputFrame parseControls(int lineNumber, Token word) {
        String s = word.text();
        if (s.equalsIgnoreCase("none")) {
            return InputFrame.NONE;
        }
        InputFrame frame = InputFrame.NONE;
        int partStart = 0;
        while (true) {
            int plus = s.indexOf('+', partStart);
            int partEnd = plus < 0 ? s.length() : plus;
            String part = s.substring(partStart, partEnd);
            int column = word.start() + partStart + 1;
            frame = addControl(lineNumber, column, s, part, frame);
            if (plus < 0) {
                return frame;
            }
            partStart = plus + 1;
        }
    }

    private InputFrame addControl(int lineNumber, int column, String word, String part, InputFrame frame) {
        if (part.isEmpty()) {
            throw error(lineNumber, column, "empty control name in " + Echo.quote(word)
                    + ", expected a control name before and after each '+'");
        }
        if (part.equalsIgnoreCase("none")) {
            throw error(lineNumber, column, "'none' cannot be combined with other controls in " + Echo.quote(word));
        }
        Control control = Control.byName(part);
        if (control == null) {
            throw error(lineNumber, column, "unknown control " + Echo.quote(part) + ", expected one of "
                    + Control.allNames() + " (or none)");
        }
        if (frame.holds(control)) {
            throw error(lineNumber, column, "control " + Echo.quote(part) + " is listed twice in " + Echo.quote(word));
        }
        return frame.with(control);
    }

    private FormatException error(int line, int column, String detail) {
        return new FormatException(file, line, column, detail);
    }

    /** A whitespace-separated word of a line and where it starts (0-based, in chars). */
    private record Token(String text, int start) {
        int end() {
            return start + text.length();
        }

        static List<Token> split(String line) {
            List<Token> tokens = new ArrayList<>();
            int i = 0;
            while (i < line.length()) {
                while (i < line.length() && Character.isWhitespace(line.charAt(i))) {
                    i++;
                }
                int start = i;
                while (i < line.length() && !Character.isWhitespace(line.charAt(i))) {
                    i++;
                }
                if (i > start) {
                    tokens.add(new Token(line.substring(start, i), start));
                }
            }
            return tokens;
        }
    }
}
