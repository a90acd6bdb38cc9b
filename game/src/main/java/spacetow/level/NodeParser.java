package spacetow.level;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.core.StreamReadConstraints;
import java.io.IOException;
import java.io.Reader;
import java.io.StringReader;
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
 * would report without a location). Values are counted as they are read, in the one pass that
 * builds the tree, and the count comes first: once any mistake is found, or the count passes
 * {@link #MAX_VALUES}, nothing more is built and the rest of the file is only counted, so that a
 * file with too many values is refused as such (with how many it holds) whatever else is wrong
 * with it, and the tree never grows past the limit.
 *
 * <p>One array may be streamed ({@link Items}): the items of a field of the top-level object (a
 * scene's bodies) are handed over one by one as each is read, and the tree keeps only an empty
 * array in their place, so the whole file is never held as a tree.
 */
final class NodeParser {
    /** Deep nesting has no use in a scene; this bounds the recursion. */
    static final int MAX_DEPTH = 64;
    /**
     * The most values (objects, arrays, strings, numbers...) a file may hold: a 100 000-body scene
     * of named eight-sided polygons holds about 3 600 000 (36 a body). Counted as they are read,
     * so the tree never holds more (docs/scene-format.md#limits has the memory it takes).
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

    /** Takes the items of the streamed array, each as soon as it has been read, in file order. */
    interface Items {
        void item(int index, Node item);

        /** The (empty) array left in the tree in place of the streamed one, once all its items are read. */
        void streamedAs(Node array);
    }

    private final String file;
    /** The field of the top-level object whose array is streamed to {@link #items}, or null. */
    private final String streamedField;
    private final Items items;
    private int depth;
    /** The values read so far, every one counted, built or not. */
    private long values;
    private int overLine;
    private int overColumn;
    /**
     * The names, values and key places of the object or array being read at each depth, reused
     * from one to the next (a node copies what it keeps), so that reading a million small objects
     * does not make a million sets of lists. Deterministic: only ever indexed by depth.
     */
    private final List<String>[] scratchNames = scratch();
    private final List<Node>[] scratchNodes = scratch();
    private final long[][] scratchPositions = new long[MAX_DEPTH + 1][4];
    /** Short texts met so far, each kept once; only looked up, never iterated. */
    private final Map<String, String> sharedTexts = new TreeMap<>();

    NodeParser(String file) {
        this(file, null, null);
    }

    /** A parser that hands the items of the top-level field {@code streamedField}, when an array, to {@code items}. */
    NodeParser(String file, String streamedField, Items items) {
        this.file = file;
        this.streamedField = streamedField;
        this.items = items;
    }

    /** One empty list per depth a container can be read at (1 to {@link #MAX_DEPTH}; 0 unused). */
    @SuppressWarnings("unchecked")
    private static <T> List<T>[] scratch() {
        List<T>[] lists = new List[MAX_DEPTH + 1];
        for (int i = 0; i < lists.length; i++) {
            lists[i] = new ArrayList<>();
        }
        return lists;
    }

    /** The tree of {@code text}, whose streamed array's items have gone to the {@link Items}; one parser, one text. */
    Node parse(String text) {
        try (JsonParser parser = FACTORY.createParser(reader(text))) {
            try {
                return document(parser);
            } catch (FormatException mistake) {
                countRest(parser);
                throw values > MAX_VALUES ? tooManyValues() : mistake;
            } catch (JsonProcessingException e) {
                JsonLocation at = e.getLocation();
                int line = at == null ? 0 : at.getLineNr();
                int column = at == null ? 0 : at.getColumnNr();
                throw new FormatException(file, line, column, "malformed JSON: " + firstLine(e.getOriginalMessage()));
            }
        } catch (IOException e) {
            throw new FormatException(file, 0, 0, "cannot read: " + e.getMessage());
        }
    }

    /** The text without a byte-order mark, as some editors write: it is not JSON, and columns count from after it. */
    private static Reader reader(String text) throws IOException {
        Reader reader = new StringReader(text);
        if (text.startsWith("\uFEFF")) {
            reader.skip(1);
        }
        return reader;
    }

    private Node document(JsonParser parser) throws IOException {
        if (next(parser) == null) {
            throw new FormatException(file, 1, 1, "file is empty, expected a JSON object");
        }
        Node root = value(parser);
        if (next(parser) != null) {
            JsonLocation at = parser.currentTokenLocation();
            throw new FormatException(file, at.getLineNr(), at.getColumnNr(),
                    "unexpected content after the end of the JSON document");
        }
        return root;
    }

    /**
     * The next token, counting it if it is a value: the first value over {@link #MAX_VALUES}
     * stops the building, and where it is written goes into the refusal.
     */
    private JsonToken next(JsonParser p) throws IOException {
        JsonToken t = p.nextToken();
        if (counted(p, t) && values > MAX_VALUES) {
            throw tooManyValues();
        }
        return t;
    }

    /** Whether {@code t} is a value, counting it if so and noting where the first value over the limit is. */
    private boolean counted(JsonParser p, JsonToken t) {
        if (t == null || t == JsonToken.END_OBJECT || t == JsonToken.END_ARRAY || t == JsonToken.FIELD_NAME) {
            return false;
        }
        if (++values == MAX_VALUES + 1L) {
            JsonLocation at = p.currentTokenLocation();
            overLine = at.getLineNr();
            overColumn = at.getColumnNr();
        }
        return true;
    }

    /**
     * After a mistake, the rest of the file counted without building anything, so the refusal can
     * say how many values it holds; unreadable JSON ends the count where it is.
     */
    private void countRest(JsonParser p) {
        try {
            for (JsonToken t = p.nextToken(); t != null; t = p.nextToken()) {
                counted(p, t);
            }
        } catch (IOException e) {
            // malformed or beyond Jackson's bounds: the count ends here
        }
    }

    private FormatException tooManyValues() {
        return new FormatException(file, overLine, overColumn, "the file holds " + values + " JSON values, more than the "
                + MAX_VALUES + " a scene or level may hold (this is the first value over)");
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
        List<String> names = scratchNames[depth];
        List<Node> fields = scratchNodes[depth];
        long[] keyPositions = scratchPositions[depth];
        Map<String, Integer> seen = null;
        while (next(p) == JsonToken.FIELD_NAME) {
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
                scratchPositions[depth] = keyPositions;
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
            boolean streamed = next(p) == JsonToken.START_ARRAY && depth == 1 && name.equals(streamedField);
            fields.add(streamed ? streamedArray(p) : value(p));
        }
        Node object = Node.object(line, column, names, fields, Arrays.copyOf(keyPositions, names.size()));
        names.clear();
        fields.clear();
        depth--;
        return object;
    }

    private Node array(JsonParser p, int line, int column) throws IOException {
        enter(line, column);
        List<Node> elements = scratchNodes[depth];
        while (next(p) != JsonToken.END_ARRAY) {
            elements.add(value(p));
        }
        Node array = Node.array(line, column, elements);
        elements.clear();
        depth--;
        return array;
    }

    /** The streamed array: each item to {@link #items} once read, and an empty array at its place in the tree. */
    private Node streamedArray(JsonParser p) throws IOException {
        JsonLocation at = p.currentTokenLocation();
        enter(at.getLineNr(), at.getColumnNr());
        int index = 0;
        while (next(p) != JsonToken.END_ARRAY) {
            items.item(index++, value(p));
        }
        depth--;
        Node placeholder = Node.array(at.getLineNr(), at.getColumnNr(), List.of());
        items.streamedAs(placeholder);
        return placeholder;
    }

    private static String firstLine(String message) {
        if (message == null) {
            return "unreadable JSON";
        }
        int newline = message.indexOf('\n');
        return newline < 0 ? message : message.substring(0, newline);
    }
}
