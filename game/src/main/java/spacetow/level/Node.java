package spacetow.level;

import java.util.List;
import spacetow.input.Echo;

/**
 * One JSON value with the line and column where it starts, so that validation, which runs after
 * parsing, can still point at the exact place of a mistake (Jackson's tree model drops
 * locations). Object fields keep their file order so that checks and error messages come out in
 * the order the user wrote them.
 *
 * <p>Compact, because a file may hold millions of values (a scene's bodies are streamed, but one
 * body, a level's walls or a polygon may be large): an object keeps its values in an array and its
 * names as {@link FieldNames}, which objects with the same names in the same order share, an array
 * its items in one, and no value keeps an empty collection of its own. What only a
 * message needs is not kept: a key's place is found by reading its object again ({@link JsonSource#keyOf}),
 * a number's characters are read from the file's text ({@link #text(JsonSource)}).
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

    private static final Node[] NO_NODES = new Node[0];

    final Kind kind;
    final int line;
    final int column;
    /** Where the value starts in the text the parser read, in characters from its start. */
    final int offset;
    /** The value as written (for strings, the decoded string); null for a number, whose text is in the file. */
    private final String text;
    final double number;
    final boolean integral;
    /** An object's field names, in file order (none for anything else). */
    private final FieldNames names;
    /** An object's field values, in the order of {@link #names}, or an array's items. */
    private final Node[] values;
    private Node(Kind kind, int line, int column, int offset, String text, double number, boolean integral, FieldNames names,
            Node[] values) {
        this.kind = kind;
        this.line = line;
        this.column = column;
        this.offset = offset;
        this.text = text;
        this.number = number;
        this.integral = integral;
        this.names = names;
        this.values = values;
    }

    static Node scalar(Kind kind, int line, int column, int offset, String text) {
        return new Node(kind, line, column, offset, text, 0.0, false, FieldNames.NONE, NO_NODES);
    }

    /** A number starting at {@code offset}; its text is read from the file when a message shows it. */
    static Node number(int line, int column, int offset, double number, boolean integral) {
        return new Node(Kind.NUMBER, line, column, offset, null, number, integral, FieldNames.NONE, NO_NODES);
    }

    /** An object of the fields {@code names} with their values, in the same order. */
    static Node object(int line, int column, int offset, FieldNames names, List<Node> values) {
        return new Node(Kind.OBJECT, line, column, offset, "{...}", 0.0, false, names, values.toArray(NO_NODES));
    }

    static Node array(int line, int column, int offset, List<Node> items) {
        return new Node(Kind.ARRAY, line, column, offset, "[...]", 0.0, false, FieldNames.NONE, items.toArray(NO_NODES));
    }

    /** A place in a file as one number: line in the high 32 bits, column in the low. */
    static long position(int line, int column) {
        return ((long) line << 32) | (column & 0xFFFFFFFFL);
    }

    /** Whether this object has the field {@code name}. */
    boolean has(String name) {
        return find(name) >= 0;
    }

    /** The value of this object's field {@code name}, or null. */
    Node get(String name) {
        int at = find(name);
        return at < 0 ? null : values[at];
    }

    /** The place of this object's field {@code name} among its fields, or -1. */
    int find(String name) {
        return names.find(name);
    }

    /** How many fields this object has. */
    int fieldCount() {
        return names.count();
    }

    /** The name of this object's field {@code i}, in file order. */
    String name(int i) {
        return names.get(i);
    }

    /** The value of this object's field {@code i}, in file order. */
    Node value(int i) {
        return values[i];
    }

    /** How many items this array holds. */
    int size() {
        return values.length;
    }

    /** This array's item {@code i}. */
    Node item(int i) {
        return values[i];
    }

    /** The value as written in {@code source} (for strings, the decoded string); used in messages. */
    String text(JsonSource source) {
        return text != null ? text : source.numberAt(offset);
    }

    /** The value for messages: strings quoted, everything else as written. */
    String shown(JsonSource source) {
        return kind == Kind.STRING ? Echo.quote(text) : text(source);
    }
}
