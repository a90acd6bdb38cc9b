package spacetow.level;

import java.io.IOException;
import java.io.Reader;
import java.io.StringReader;

/**
 * One JSON file being read: its name for messages and its text, so that what a message needs and
 * the reading does not is made from the text only when a message is made. The parser keeps where
 * each value starts (line, column, offset) and nothing of where its key is written, nor the
 * characters of a number: a scene of a million bodies would otherwise keep or make them millions
 * of times for the one message, if any, that names them.
 */
final class JsonSource {
    final String file;
    private final String text;
    /** Characters before the JSON that the parser does not see (a byte-order mark): its offsets start after them. */
    private final int skipped;
    /** The fields asked for per object, shared by every object of this file. */
    final ExpectedFields nothingAsked = ExpectedFields.nothing();

    JsonSource(String file, String text) {
        this.file = file;
        this.text = text;
        // A byte-order mark, as some editors write, is not JSON; columns count from after it.
        this.skipped = text.startsWith("\uFEFF") ? 1 : 0;
    }

    /** The text as the parser reads it. */
    Reader reader() throws IOException {
        Reader reader = new StringReader(text);
        reader.skip(skipped);
        return reader;
    }

    /** A number as written, from the offset of its first character (the parser checked its syntax). */
    String numberAt(int offset) {
        int start = offset + skipped;
        int end = start;
        while (end < text.length() && isNumberChar(text.charAt(end))) {
            end++;
        }
        return text.substring(start, end);
    }

    private static boolean isNumberChar(char c) {
        return c >= '0' && c <= '9' || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
    }

    /**
     * Where the key of the field whose value is {@code value} is written, as {@link Node#position}
     * encodes it: found by reading back from the value over the colon to the key's opening quote
     * (a quote inside a key is escaped by an odd number of backslashes), counting line breaks as the
     * parser does ({@code \n}, {@code \r} and {@code \r\n} each one).
     */
    long keyOf(Node value) {
        int valueAt = value.offset + skipped;
        int at = valueAt - 1;
        int breaks = 0;
        for (int pass = 0; pass < 2; pass++) {
            for (; isWhitespace(text.charAt(at)); at--) {
                breaks += isBreak(at) ? 1 : 0;
            }
            at--; // the colon, then the key's closing quote
        }
        while (text.charAt(at) != '"' || backslashesBefore(at) % 2 == 1) {
            at--;
        }
        int line = value.line - breaks;
        if (breaks == 0) {
            return Node.position(line, value.column - (valueAt - at));
        }
        int lineStart = at;
        while (lineStart > skipped && text.charAt(lineStart - 1) != '\n' && text.charAt(lineStart - 1) != '\r') {
            lineStart--;
        }
        return Node.position(line, at - lineStart + 1);
    }

    private static boolean isWhitespace(char c) {
        return c == ' ' || c == '\t' || c == '\n' || c == '\r';
    }

    /** Whether the character at {@code at} ends a line: a {@code \n}, or a {@code \r} not followed by one. */
    private boolean isBreak(int at) {
        char c = text.charAt(at);
        return c == '\n' || c == '\r' && (at + 1 >= text.length() || text.charAt(at + 1) != '\n');
    }

    private int backslashesBefore(int at) {
        int count = 0;
        while (text.charAt(at - 1 - count) == '\\') {
            count++;
        }
        return count;
    }
}
