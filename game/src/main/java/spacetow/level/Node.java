package spacetow.level;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import spacetow.input.Echo;

/**
 * One JSON value with the line and column where it starts, so that validation, which runs after
 * parsing, can still point at the exact place of a mistake (Jackson's tree model drops
 * locations). Object fields keep their file order ({@link LinkedHashMap}) so that checks and
 * error messages come out in the order the user wrote them.
 */
final class Node {
    enum Kind {
        OBJECT("an object"), ARRAY("an array"), STRING("a string"), NUMBER("a number"),
        BOOLEAN("true or false"), NULL("null");

        final String description;

        Kind(String description) {
            this.description = description;
        }
    }

    final Kind kind;
    final int line;
    final int column;
    /** The value as written in the file (for strings, the decoded string); used in messages. */
    final String text;
    final double number;
    final boolean integral;
    final Map<String, Node> fields;
    final Map<String, Node> keys;
    final List<Node> items;

    private Node(Kind kind, int line, int column, String text, double number, boolean integral,
            Map<String, Node> fields, Map<String, Node> keys, List<Node> items) {
        this.kind = kind;
        this.line = line;
        this.column = column;
        this.text = text;
        this.number = number;
        this.integral = integral;
        this.fields = fields;
        this.keys = keys;
        this.items = items;
    }

    static Node scalar(Kind kind, int line, int column, String text, double number, boolean integral) {
        return new Node(kind, line, column, text, number, integral, Map.of(), Map.of(), List.of());
    }

    /** An object; {@code keys} maps each field name to a node located at the key itself. */
    static Node object(int line, int column, Map<String, Node> fields, Map<String, Node> keys) {
        return new Node(Kind.OBJECT, line, column, "{...}", 0.0, false, fields, keys, List.of());
    }

    static Node array(int line, int column, List<Node> items) {
        return new Node(Kind.ARRAY, line, column, "[...]", 0.0, false, Map.of(), Map.of(), List.copyOf(items));
    }

    /** The value for messages: strings quoted, everything else as written. */
    String shown() {
        return kind == Kind.STRING ? Echo.quote(text) : text;
    }
}
