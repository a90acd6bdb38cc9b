package spacetow.level;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.core.StreamReadConstraints;
import com.fasterxml.jackson.core.base.ParserBase;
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
 * keeps the line, column and offset of its first character, read from the parser's numbers for
 * its token without making a {@link JsonLocation} (one per value would be most of what reading a
 * large scene makes; {@code NodeParserLocationTest} holds them to Jackson's locations). Syntax
 * errors, duplicate keys, trailing content and the size limits ({@code docs/scene-format.md#limits})
 * are reported here as {@link FormatException}s; meaning is checked later.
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
 * array in their place, so the whole file is never held as a tree; the items no longer wanted
 * (those after a mistaken body) are read and checked alike but not built.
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

    static final JsonFactory FACTORY = JsonFactory.builder()
            .streamReadConstraints(StreamReadConstraints.builder().maxNestingDepth(MAX_DEPTH + 1)
                    .maxStringLength(Integer.MAX_VALUE).maxNameLength(Integer.MAX_VALUE)
                    .maxNumberLength(Integer.MAX_VALUE).build())
            .build();

    /** Objects with more keys than this check for a repeated key through a map of them, not a scan. */
    private static final int SCANNED_KEYS = 8;

    /** Takes the items of the streamed array, each as soon as it has been read, in file order. */
    interface Items {
        /** Whether the next item is wanted: one that is not is still read and checked as JSON, but not built. */
        boolean wanted();

        void item(int index, Node item);

        /** The (empty) array left in the tree in place of the streamed one, once all its items are read. */
        void streamedAs(Node array);
    }

    private final JsonSource source;
    private final String file;
    /** The field of the top-level object whose array is streamed to {@link #items}, or null. */
    private final String streamedField;
    private final Items items;
    private int depth;
    /** Whether values are being built: not while the items the {@link Items} no longer want are read. */
    private boolean building = true;
    /** The values read so far, every one counted, built or not. */
    private long values;
    private int overLine;
    private int overColumn;
    /**
     * The names and values of the object or array being read at each depth, reused from one to the
     * next (a node copies what it keeps), so that reading a million small objects does not make a
     * million sets of lists. Deterministic: only ever indexed by depth.
     */
    private final List<String>[] scratchNames = scratch();
    private final List<Node>[] scratchNodes = scratch();
    /** The names of the last object read at each depth: the next one with the same names shares them. */
    private final FieldNames[] lastNames = new FieldNames[MAX_DEPTH + 1];
    private final SharedTexts sharedTexts = new SharedTexts();
    private final SharedNumbers sharedNumbers = new SharedNumbers();

    NodeParser(JsonSource source) {
        this(source, null, null);
    }

    /** A parser that hands the items of the top-level field {@code streamedField}, when an array, to {@code items}. */
    NodeParser(JsonSource source, String streamedField, Items items) {
        this.source = source;
        this.file = source.file;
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

    /** The tree of the source's text, whose streamed array's items have gone to the {@link Items}; one parser, one text. */
    Node parse() {
        try (JsonParser parser = FACTORY.createParser(source.reader())) {
            try {
                return document((ParserBase) parser);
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

    private Node document(ParserBase parser) throws IOException {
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

    /**
     * The value at the current token, or null when not {@link #building} (checked all the same).
     * Its place is the parser's for the token: line, column and offset as the token's
     * {@link JsonLocation} would give them (Jackson's own numbers for the token count the column
     * and offset from one where the location counts from zero).
     */
    private Node value(ParserBase p) throws IOException {
        int line = p.getTokenLineNr();
        int column = p.getTokenColumnNr() - 1;
        int offset = (int) (p.getTokenCharacterOffset() - 1);
        JsonToken token = p.currentToken();
        return switch (token) {
            case START_OBJECT -> object(p, line, column, offset);
            case START_ARRAY -> array(p, line, column, offset);
            case VALUE_STRING, VALUE_NUMBER_INT, VALUE_NUMBER_FLOAT, VALUE_TRUE, VALUE_FALSE, VALUE_NULL -> {
                checkLength(p, token, line, column);
                yield building ? scalar(p, token, line, column, offset) : null;
            }
            default -> throw new FormatException(file, line, column, "unexpected JSON token " + token);
        };
    }

    /** A string longer than {@link #MAX_STRING_CHARS} or a number longer than {@link #MAX_NUMBER_CHARS} refused at its place. */
    private void checkLength(JsonParser p, JsonToken token, int line, int column) throws IOException {
        int length = p.getTextLength();
        if (token == JsonToken.VALUE_STRING && length > MAX_STRING_CHARS) {
            throw new FormatException(file, line, column, "a string of " + length + " characters, more than the "
                    + MAX_STRING_CHARS + " a scene or level may hold in one");
        }
        if (token.isNumeric() && length > MAX_NUMBER_CHARS) {
            throw new FormatException(file, line, column, "a number written with " + length + " characters, more than the "
                    + MAX_NUMBER_CHARS + " a scene or level may use for one");
        }
    }

    /** The string, number, boolean or null at the current token; short strings and numbers shared. */
    private Node scalar(JsonParser p, JsonToken token, int line, int column, int offset) throws IOException {
        return switch (token) {
            case VALUE_STRING -> Node.scalar(Node.Kind.STRING, line, column, offset,
                    sharedTexts.of(p.getTextCharacters(), p.getTextOffset(), p.getTextLength()));
            case VALUE_NUMBER_INT -> Node.number(line, column, offset, sharedNumbers.of(p), true);
            case VALUE_NUMBER_FLOAT -> Node.number(line, column, offset, sharedNumbers.of(p), false);
            case VALUE_TRUE -> Node.scalar(Node.Kind.BOOLEAN, line, column, offset, "true");
            case VALUE_FALSE -> Node.scalar(Node.Kind.BOOLEAN, line, column, offset, "false");
            default -> Node.scalar(Node.Kind.NULL, line, column, offset, "null");
        };
    }

    /** Entering an object or array at (line, column): refused when it would nest deeper than {@link #MAX_DEPTH}. */
    private void enter(int line, int column) {
        if (++depth > MAX_DEPTH) {
            throw new FormatException(file, line, column, "nesting " + depth + " levels deep here, more than the "
                    + MAX_DEPTH + " levels a scene or level may nest");
        }
    }

    private Node object(ParserBase p, int line, int column, int offset) throws IOException {
        enter(line, column);
        List<String> names = scratchNames[depth];
        List<Node> fields = scratchNodes[depth];
        Map<String, Integer> seen = null;
        while (next(p) == JsonToken.FIELD_NAME) {
            String name = fieldName(p);
            int first = names.size() <= SCANNED_KEYS ? names.indexOf(name) : seen.getOrDefault(name, -1);
            if (first >= 0) {
                JsonLocation keyAt = p.currentTokenLocation();
                throw new FormatException(file, keyAt.getLineNr(), keyAt.getColumnNr(), "duplicate field "
                        + Echo.quote(name) + ", first given at line " + (int) (source.keyOf(offset, line, column, name) >>> 32)
                        + ", expected each field once");
            }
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
        Node object = null;
        if (building) {
            lastNames[depth] = FieldNames.of(names, lastNames[depth]);
            object = Node.object(line, column, offset, lastNames[depth], fields);
        }
        names.clear();
        fields.clear();
        depth--;
        return object;
    }

    /**
     * A field's name, refused at its key when longer than {@link #MAX_STRING_CHARS}. Jackson
     * already holds each name once per file, so it is not shared again.
     */
    private String fieldName(JsonParser p) throws IOException {
        int length = p.getTextLength();
        if (length > MAX_STRING_CHARS) {
            JsonLocation keyAt = p.currentTokenLocation();
            throw new FormatException(file, keyAt.getLineNr(), keyAt.getColumnNr(), "a field name of " + length
                    + " characters, more than the " + MAX_STRING_CHARS + " a scene or level may hold in one");
        }
        return p.currentName();
    }

    private Node array(ParserBase p, int line, int column, int offset) throws IOException {
        enter(line, column);
        List<Node> elements = scratchNodes[depth];
        while (next(p) != JsonToken.END_ARRAY) {
            elements.add(value(p));
        }
        Node array = building ? Node.array(line, column, offset, elements) : null;
        elements.clear();
        depth--;
        return array;
    }

    /** The streamed array: each item to {@link #items} once read, and an empty array at its place in the tree. */
    private Node streamedArray(ParserBase p) throws IOException {
        int line = p.getTokenLineNr();
        int column = p.getTokenColumnNr() - 1;
        int offset = (int) (p.getTokenCharacterOffset() - 1);
        enter(line, column);
        int index = 0;
        while (next(p) != JsonToken.END_ARRAY) {
            building = items.wanted();
            Node item = value(p);
            if (building) {
                items.item(index, item);
            }
            index++;
        }
        building = true;
        depth--;
        Node placeholder = Node.array(line, column, offset, List.of());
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
