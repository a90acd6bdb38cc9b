package spacetow.level;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.core.StreamReadConstraints;
import java.io.IOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import spacetow.input.Echo;
import spacetow.input.FormatException;

/**
 * Reads JSON text into a located {@link Node} tree with Jackson's streaming parser: every value
 * keeps the line and column of its first character ({@link JsonLocation}). Syntax errors, duplicate
 * keys and trailing content are reported here as {@link FormatException}s; meaning is checked later.
 */
final class NodeParser {
    /** Deep nesting has no use in a level; this bounds the recursion. */
    private static final int MAX_DEPTH = 64;
    /**
     * The most values (objects, arrays, strings, numbers...) a file may hold: about 100 000 bodies.
     * Counted while parsing, so a huge file is refused before its tree is built, not after.
     */
    static final int MAX_VALUES = 1_000_000;

    private static final JsonFactory FACTORY = JsonFactory.builder()
            .streamReadConstraints(StreamReadConstraints.builder().maxNestingDepth(MAX_DEPTH).build())
            .build();

    private final String file;
    private int values;

    NodeParser(String file) {
        this.file = file;
    }

    Node parse(String text) {
        // A byte-order mark, as some editors write, is not JSON; columns count from after it.
        String body = text.startsWith("\uFEFF") ? text.substring(1) : text;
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

    private Node value(JsonParser p) throws IOException {
        JsonLocation at = p.currentTokenLocation();
        int line = at.getLineNr();
        int column = at.getColumnNr();
        JsonToken token = p.currentToken();
        if (++values > MAX_VALUES) {
            throw new FormatException(file, line, column, "more than " + MAX_VALUES + " JSON values, the most a scene"
                    + " or level may hold (about 100 000 bodies)");
        }
        return switch (token) {
            case START_OBJECT -> object(p, line, column);
            case START_ARRAY -> array(p, line, column);
            case VALUE_STRING -> Node.scalar(Node.Kind.STRING, line, column, p.getText(), 0.0, false);
            case VALUE_NUMBER_INT -> Node.scalar(Node.Kind.NUMBER, line, column, p.getText(), p.getDoubleValue(), true);
            case VALUE_NUMBER_FLOAT ->
                    Node.scalar(Node.Kind.NUMBER, line, column, p.getText(), p.getDoubleValue(), false);
            case VALUE_TRUE, VALUE_FALSE -> Node.scalar(Node.Kind.BOOLEAN, line, column, p.getText(), 0.0, false);
            case VALUE_NULL -> Node.scalar(Node.Kind.NULL, line, column, "null", 0.0, false);
            default -> throw new FormatException(file, line, column, "unexpected JSON token " + token);
        };
    }

    private Node object(JsonParser p, int line, int column) throws IOException {
        Map<String, Node> fields = new LinkedHashMap<>();
        Map<String, Node> keys = new LinkedHashMap<>();
        while (p.nextToken() == JsonToken.FIELD_NAME) {
            String name = p.currentName();
            JsonLocation keyAt = p.currentTokenLocation();
            Node key = Node.scalar(Node.Kind.STRING, keyAt.getLineNr(), keyAt.getColumnNr(), name, 0.0, false);
            if (keys.containsKey(name)) {
                Node first = keys.get(name);
                throw new FormatException(file, key.line, key.column, "duplicate field " + Echo.quote(name)
                        + ", first given at line " + first.line + ", expected each field once");
            }
            p.nextToken();
            keys.put(name, key);
            fields.put(name, value(p));
        }
        return Node.object(line, column, fields, keys);
    }

    private Node array(JsonParser p, int line, int column) throws IOException {
        List<Node> items = new ArrayList<>();
        while (p.nextToken() != JsonToken.END_ARRAY) {
            items.add(value(p));
        }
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
