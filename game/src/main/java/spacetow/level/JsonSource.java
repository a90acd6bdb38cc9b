package spacetow.level;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonToken;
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
        return readerFrom(0);
    }

    /** The text as the parser reads it, from {@code offset} on. */
    private Reader readerFrom(int offset) throws IOException {
        Reader reader = new StringReader(text);
        reader.skip(skipped + (long) offset);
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
     * Where the first key {@code name} of the object that starts at {@code offset}, {@code line} and
     * {@code column} is written, as {@link Node#position} encodes it: found by reading the object
     * again with the same parser, so the place is the one the parser itself gives the key (its
     * lines count from the object's, and so do its columns on the object's first line). Only a
     * message needs it, so the first reading keeps no key's place.
     */
    long keyOf(int offset, int line, int column, String name) {
        try (JsonParser again = NodeParser.FACTORY.createParser(readerFrom(offset))) {
            int depth = 0;
            for (JsonToken t = again.nextToken(); t != null; t = again.nextToken()) {
                if (t == JsonToken.START_OBJECT || t == JsonToken.START_ARRAY) {
                    depth++;
                } else if (t == JsonToken.END_OBJECT || t == JsonToken.END_ARRAY) {
                    depth--;
                } else if (t == JsonToken.FIELD_NAME && depth == 1 && again.currentName().equals(name)) {
                    JsonLocation at = again.currentTokenLocation();
                    int atColumn = at.getLineNr() == 1 ? column + at.getColumnNr() - 1 : at.getColumnNr();
                    return Node.position(line + at.getLineNr() - 1, atColumn);
                }
            }
        } catch (IOException e) {
            throw new IllegalStateException("the object at offset " + offset + " of " + file + " reads differently again", e);
        }
        throw new IllegalStateException("the object at offset " + offset + " of " + file + " has no key " + name);
    }
}
