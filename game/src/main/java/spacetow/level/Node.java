package spacetow.level;

import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import spacetow.input.Echo;

/**
 * One JSON value with the line and column where it starts, so that validation, which runs after
 * parsing, can still point at the exact place of a mistake (Jackson's tree model drops
 * locations). Object fields keep their file order so that checks and error messages come out in
 * the order the user wrote them.
 *
 * <p>Compact, because a file may hold millions of values (a scene's bodies are streamed, but one
 * body, a level's walls or a polygon may be large): an object keeps its names, values and key
 * positions in three arrays (looked up by a scan, or through a name index once it has more than
 * {@link #SCANNED_FIELDS} fields), an array its items in one, and no value keeps an empty
 * collection of its own.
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

    /** Objects with up to this many fields are searched by a scan; larger ones get a name index. */
    private static final int SCANNED_FIELDS = 8;
    private static final String[] NO_NAMES = new String[0];
    private static final Node[] NO_NODES = new Node[0];
    private static final long[] NO_POSITIONS = new long[0];

    final Kind kind;
    final int line;
    final int column;
    /** The value as written in the file (for strings, the decoded string); used in messages. */
    final String text;
    final double number;
    final boolean integral;
    /** An object's field names, in file order (empty for anything else). */
    private final String[] names;
    /** An object's field values, in the order of {@link #names}, or an array's items. */
    private final Node[] values;
    /** Where each of an object's keys is written: line in the high 32 bits, column in the low. */
    private final long[] keyPositions;
    /** Field name to its place in {@link #names}, for objects with many fields; only looked up, never iterated. */
    private final Map<String, Integer> nameIndex;

    private Node(Kind kind, int line, int column, String text, double number, boolean integral, String[] names,
            Node[] values, long[] keyPositions) {
        this.kind = kind;
        this.line = line;
        this.column = column;
        this.text = text;
        this.number = number;
        this.integral = integral;
        this.names = names;
        this.values = values;
        this.keyPositions = keyPositions;
        this.nameIndex = names.length > SCANNED_FIELDS ? indexOf(names) : null;
    }

    static Node scalar(Kind kind, int line, int column, String text, double number, boolean integral) {
        return new Node(kind, line, column, text, number, integral, NO_NAMES, NO_NODES, NO_POSITIONS);
    }

    /** An object of the fields {@code names} (distinct, in file order) with their values and the places of their keys. */
    static Node object(int line, int column, List<String> names, List<Node> values, long[] keyPositions) {
        return new Node(Kind.OBJECT, line, column, "{...}", 0.0, false, names.toArray(NO_NAMES),
                values.toArray(NO_NODES), keyPositions);
    }

    static Node array(int line, int column, List<Node> items) {
        return new Node(Kind.ARRAY, line, column, "[...]", 0.0, false, NO_NAMES, items.toArray(NO_NODES), NO_POSITIONS);
    }

    /** The place of a key in {@link #keyPositions}' encoding. */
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

    /** This object's field names in file order. */
    List<String> names() {
        return List.of(names);
    }

    /** The key of this object's field {@code name} as a string node at its place, or null. */
    Node key(String name) {
        int at = find(name);
        if (at < 0) {
            return null;
        }
        long position = keyPositions[at];
        return scalar(Kind.STRING, (int) (position >>> 32), (int) position, name, 0.0, false);
    }

    /** How many items this array holds. */
    int size() {
        return values.length;
    }

    /** This array's item {@code i}. */
    Node item(int i) {
        return values[i];
    }

    /** The value for messages: strings quoted, everything else as written. */
    String shown() {
        return kind == Kind.STRING ? Echo.quote(text) : text;
    }

    private int find(String name) {
        if (nameIndex != null) {
            Integer at = nameIndex.get(name);
            return at == null ? -1 : at;
        }
        for (int i = 0; i < names.length; i++) {
            if (names[i].equals(name)) {
                return i;
            }
        }
        return -1;
    }

    private static Map<String, Integer> indexOf(String[] names) {
        Map<String, Integer> index = new TreeMap<>();
        for (int i = 0; i < names.length; i++) {
            index.put(names[i], i);
        }
        return index;
    }
}
