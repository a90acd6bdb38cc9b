package spacetow.level;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.core.StreamReadConstraints;
import java.io.IOException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import spacetow.input.Echo;
import spacetow.input.FormatException;

/**
 * Reads JSON text into a located {@link Node} tree with Jackson's streaming parser: every value
 * keeps the line and column of its first character ({@link JsonLocation}). Syntax errors, duplicate
 * keys, trailing content and the size limits ({@code docs/scene-format.md#limits}) are reported
 * here as {@link FormatException}s; meaning is checked later.
 *
 * <p>The limits are ours, not Jackson's, so every refusal names the place, the limit and how large
 * the input was: Jackson's own constraints are set beyond ours and only catch what ours cannot (they
 * would report without a location). The value count is checked by a first streaming pass that
 * builds nothing, so a file with too many values is refused before its tree is allocated.
 */
final class NodeParser {
    /** Deep nesting has no use in a scene; this bounds the recursion. */
    static final int MAX_DEPTH = 64;
    /**
     * The most values (objects, arrays, strings, numbers...) a file may hold: a 100 000-body scene
     * of named eight-sided polygons holds about 3 600 000 (36 a body). Counted before the tree is
     * built, whose size it bounds (docs/scene-format.md#limits has the memory it takes).
     */
    static final int MAX_VALUES = 5_000_000;
    /** The longest string or field name, in characters: far beyond any name or description. */
    static final int MAX_STRING_CHARS = 1_000_000;
    /** The longest number as written, in characters (more digits than a double can hold, many times). */
    static final int MAX_NUMBER_CHARS = 1_000;

    private static final JsonFactory FACTORY = JsonFactory.builder()
            .streamReadConstraints(StreamReadConstraints.builder().maxNestingDepth(MAX_DEPTH + 1)
                    .maxStringLength(Integer.MAX_VALUE).maxNameLength(Integer.MAX_VALUE)
                    .maxNumberLength(Integer.MAX_VALUE).build())
            .build();

    /** Objects with more keys than this check for a repeated key through a map of them, not a scan. */
    private static final int SCANNED_KEYS = 8;
    /** Texts up to this long are shared between equal values ({@link #shared}): names, kinds and short numbers repeat. */
    private static final int SHARED_TEXT_CHARS = 24;
    /** How many distinct short texts are shared at most, so the sharing itself stays small. */
    private static final int SHARED_TEXTS = 4096;

    private final String file;
    private int depth;
    /** Short texts met so far, each kept once; only looked up, never iterated. */
    private final Map<String, String> sharedTexts = new TreeMap<>();

    NodeParser(String file) {
        this.file = file;
    }

    Node parse(String text) {
        // A byte-order mark, as some editors write, is not JSON; columns count from after it.
        String body = text.startsWith("\uFEFF") ? text.substring(1) : text;
        countValues(body);
        try (JsonParser parser = FACTORY.createParser(body)) {
            JsonToken first = parser.nextToken();
            if (first == null) {
                throw new FormatException(file, 1, 1, "file is empty, expected a JSON object");
            }
            Node root = value(parser);
            if (parser.nextToken() != null) {
                JsonLocation at = parser.currentTokenLocation();
                throw new FormatException(file, at.getLineNr(), at.getColumnNr(),
                        "unexpected content after the end of the JSON document");
            }
            return root;
        } catch (JsonProcessingException e) {
            JsonLocation at = e.getLocation();
            int line = at == null ? 0 : at.getLineNr();
            int column = at == null ? 0 : at.getColumnNr();
            throw new FormatException(file, line, column, "malformed JSON: " + firstLine(e.getOriginalMessage()));
        } catch (IOException e) {
            throw new FormatException(file, 0, 0, "cannot read: " + e.getMessage());
        }
    }

    /**
     * The first pass: counts the values without building anything, and refuses the file at the
     * first value over {@link #MAX_VALUES}, saying how many it holds. Syntax errors are left to the
     * second pass, which reports them at their place.
     */
    private void countValues(String body) {
        long count = 0;
        int line = 0;
        int column = 0;
        try (JsonParser parser = FACTORY.createParser(body)) {
            for (JsonToken t = parser.nextToken(); t != null; t = parser.nextToken()) {
                if (t == JsonToken.END_OBJECT || t == JsonToken.END_ARRAY || t == JsonToken.FIELD_NAME) {
                    continue;
                }
                if (++count == MAX_VALUES + 1L) {
                    JsonLocation at = parser.currentTokenLocation();
                    line = at.getLineNr();
                    column = at.getColumnNr();
                }
            }
        } catch (IOException e) {
            // malformed or beyond Jackson's bounds: the second pass reports it at its place
        }
        if (count > MAX_VALUES) {
            throw new FormatException(file, line, column, "the file holds " + count + " JSON values, more than the "
                    + MAX_VALUES + " a scene or level may hold (this is the first value over)");
        }
    }

    private Node value(JsonParser p) throws IOException {
        JsonLocation at = p.currentTokenLocation();
        int line = at.getLineNr();
        int column = at.getColumnNr();
        JsonToken token = p.currentToken();
        return switch (token) {
            case START_OBJECT -> object(p, line, column);
            case START_ARRAY -> array(p, line, column);
            case VALUE_STRING -> Node.scalar(Node.Kind.STRING, line, column, string(p, line, column, "string"), 0.0, false);
            case VALUE_NUMBER_INT -> Node.scalar(Node.Kind.NUMBER, line, column, number(p, line, column),
                    p.getDoubleValue(), true);
            case VALUE_NUMBER_FLOAT ->
                    Node.scalar(Node.Kind.NUMBER, line, column, number(p, line, column), p.getDoubleValue(), false);
            case VALUE_TRUE, VALUE_FALSE -> Node.scalar(Node.Kind.BOOLEAN, line, column, p.getText(), 0.0, false);
            case VALUE_NULL -> Node.scalar(Node.Kind.NULL, line, column, "null", 0.0, false);
            default -> throw new FormatException(file, line, column, "unexpected JSON token " + token);
        };
    }

    /** A string's text, refused at its place when longer than {@link #MAX_STRING_CHARS}. */
    private String string(JsonParser p, int line, int column, String what) throws IOException {
        int length = p.getTextLength();
        if (length > MAX_STRING_CHARS) {
            throw new FormatException(file, line, column, "a " + what + " of " + length + " characters, more than the "
                    + MAX_STRING_CHARS + " a scene or level may hold in one");
        }
        return shared(p.getText());
    }

    /** A number as written, refused at its place when longer than {@link #MAX_NUMBER_CHARS}. */
    private String number(JsonParser p, int line, int column) throws IOException {
        int length = p.getTextLength();
        if (length > MAX_NUMBER_CHARS) {
            throw new FormatException(file, line, column, "a number written with " + length + " characters, more than the "
                    + MAX_NUMBER_CHARS + " a scene or level may use for one");
        }
        return shared(p.getText());
    }

    /**
     * {@code text}, or an equal text met before: a scene's many bodies repeat the same kinds, names
     * of fields and short numbers, and each is then held once instead of once per value.
     */
    private String shared(String text) {
        if (text.length() > SHARED_TEXT_CHARS) {
            return text;
        }
        String earlier = sharedTexts.get(text);
        if (earlier != null) {
            return earlier;
        }
        if (sharedTexts.size() < SHARED_TEXTS) {
            sharedTexts.put(text, text);
        }
        return text;
    }

    /** Entering an object or array at (line, column): refused when it would nest deeper than {@link #MAX_DEPTH}. */
    private void enter(int line, int column) {
        if (++depth > MAX_DEPTH) {
            throw new FormatException(file, line, column, "nesting " + depth + " levels deep here, more than the "
                    + MAX_DEPTH + " levels a scene or level may nest");
        }
    }

    private Node object(JsonParser p, int line, int column) throws IOException {
        enter(line, column);
        List<String> names = new ArrayList<>();
        List<Node> values = new ArrayList<>();
        long[] keyPositions = new long[4];
        Map<String, Integer> seen = null;
        while (p.nextToken() == JsonToken.FIELD_NAME) {
            JsonLocation keyAt = p.currentTokenLocation();
            String name = string(p, keyAt.getLineNr(), keyAt.getColumnNr(), "field name");
            int first = names.size() <= SCANNED_KEYS ? names.indexOf(name) : seen.getOrDefault(name, -1);
            if (first >= 0) {
                throw new FormatException(file, keyAt.getLineNr(), keyAt.getColumnNr(), "duplicate field "
                        + Echo.quote(name) + ", first given at line " + (int) (keyPositions[first] >>> 32)
                        + ", expected each field once");
            }
            if (names.size() == keyPositions.length) {
                keyPositions = Arrays.copyOf(keyPositions, 2 * keyPositions.length);
            }
            keyPositions[names.size()] = Node.position(keyAt.getLineNr(), keyAt.getColumnNr());
            names.add(name);
            if (names.size() == SCANNED_KEYS + 1) {
                seen = new TreeMap<>();
                for (int i = 0; i < names.size(); i++) {
                    seen.put(names.get(i), i);
                }
            } else if (seen != null) {
                seen.put(name, names.size() - 1);
            }
            p.nextToken();
            values.add(value(p));
        }
        depth--;
        return Node.object(line, column, names, values, Arrays.copyOf(keyPositions, names.size()));
    }

    private Node array(JsonParser p, int line, int column) throws IOException {
        enter(line, column);
        List<Node> items = new ArrayList<>();
        while (p.nextToken() != JsonToken.END_ARRAY) {
            items.add(value(p));
        }
        depth--;
        return Node.array(line, column, items);
    }

    private static String firstLine(String message) {
        if (message == null) {
            return "unreadable JSON";
        }
        int newline = message.indexOf('\n');
        return newline < 0 ? message : message.substring(0, newline);
    }
}
