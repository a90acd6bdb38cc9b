package spacetow.level;

import crappy.math.Vec2;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Function;
import spacetow.input.Echo;
import spacetow.input.FormatException;

/**
 * Typed, located reads of one JSON object's fields. Each read names its field, so when the
 * object is {@link #finish() finished} every field the user wrote but no read asked for is an
 * unknown field (usually a typo), reported with the list of fields that were expected. Messages
 * carry the field's path ({@code bodies[2].shape.radius}), the value as written and the bound.
 *
 * <p>A scene may have a million bodies and each body is read through its own fields, so what only
 * a message needs is made only for a message: a path is the way to this object (its parent, field
 * and place in an array), written out when asked for, and the fields asked for are a shared
 * {@link ExpectedFields} state, not a list per object.
 */
final class Fields {
    /** Objects with more fields than this track which were asked for through the expected list, not a mask. */
    private static final int MASKED_FIELDS = 64;

    private final JsonSource source;
    private final String file;
    /** The object this one is a field or an item of (null at the top level or for an item of a streamed array). */
    private final Fields parent;
    /** The field of {@link #parent} (or of the top level) this object is, or holds it as an item; null at the top level. */
    private final String field;
    /** The object's place in the array {@link #field}, or -1 when the field is the object itself. */
    private final int index;
    private final Node node;
    /** The fields asked for, each once, in the order first asked. */
    private ExpectedFields expected;
    /** Which of the object's first {@link #MASKED_FIELDS} fields were asked for, one bit each in file order. */
    private long asked;

    private Fields(JsonSource source, Fields parent, String field, int index, Node node) {
        this.source = source;
        this.file = source.file;
        this.parent = parent;
        this.field = field;
        this.index = index;
        this.node = node;
        this.expected = source.nothingAsked;
    }

    /** Reads {@code node}, the file's top level, which must be an object. */
    static Fields top(JsonSource source, Node node) {
        return checked(new Fields(source, null, null, -1, node));
    }

    /** Reads {@code node}, which must be an object, as item {@code index} of the top-level array {@code field}. */
    static Fields item(JsonSource source, String field, int index, Node node) {
        return checked(new Fields(source, null, field, index, node));
    }

    private static Fields checked(Fields f) {
        if (f.node.kind != Node.Kind.OBJECT) {
            throw error(f.file, f.node, nameOf(f.path()) + " must be an object but was " + f.node.kind.description);
        }
        return f;
    }

    /** The way to this object, as messages write it: {@code bodies[2].shape}; empty at the top level. */
    String path() {
        if (field == null) {
            return "";
        }
        String way = parent == null ? field : parent.pathOf(field);
        return index < 0 ? way : way + "[" + index + "]";
    }

    String pathOf(String field) {
        String path = path();
        return path.isEmpty() ? field : path + "." + field;
    }

    boolean has(String field) {
        return find(field) >= 0;
    }

    /** The place of {@code field} among the object's fields, or -1; either way, the field is now expected. */
    private int find(String field) {
        expected = expected.with(field);
        int at = node.find(field);
        if (at >= 0 && at < MASKED_FIELDS) {
            asked |= 1L << at;
        }
        return at;
    }

    /** The raw node of a field that must be present. */
    Node required(String field) {
        int at = find(field);
        if (at < 0) {
            throw error(file, node, "missing field " + Echo.quote(field) + " in " + nameOf(path()));
        }
        return node.value(at);
    }

    /** The raw node of an optional field, or null. */
    Node optional(String field) {
        int at = find(field);
        return at < 0 ? null : node.value(at);
    }

    /** A present field's value as written in the file, for messages. */
    String written(String field) {
        return required(field).text(source);
    }

    Fields object(String field) {
        return checked(new Fields(source, this, field, -1, required(field)));
    }

    String string(String field) {
        return stringValue(field, -1, required(field));
    }

    String string(String field, String fallback) {
        Node value = optional(field);
        return value == null ? fallback : stringValue(field, -1, value);
    }

    double number(String field) {
        return numberValue(field, -1, -1, required(field));
    }

    double number(String field, double fallback) {
        Node value = optional(field);
        return value == null ? fallback : numberValue(field, -1, -1, value);
    }

    /** A number that must satisfy {@code test}; {@code bound} completes "must be ..." in the message. */
    double number(String field, double fallback, Bound bound) {
        Node value = optional(field);
        if (value == null) {
            return fallback;
        }
        return checked(field, value, bound);
    }

    double number(String field, Bound bound) {
        return checked(field, required(field), bound);
    }

    private double checked(String field, Node value, Bound bound) {
        double x = numberValue(field, -1, -1, value);
        if (!bound.test(x)) {
            throw error(file, value, pathOf(field) + " must be " + bound.text() + " but was " + Echo.cut(value.text(source)));
        }
        return x;
    }

    int integer(String field, int fallback, long min, long max) {
        Node value = optional(field);
        return value == null ? fallback : integerValue(field, value, min, max);
    }

    int integer(String field, long min, long max) {
        return integerValue(field, required(field), min, max);
    }

    boolean bool(String field, boolean fallback) {
        Node value = optional(field);
        if (value == null) {
            return fallback;
        }
        if (value.kind != Node.Kind.BOOLEAN) {
            throw error(file, value, pathOf(field) + " must be true or false but was " + value.shown(source));
        }
        return value.text(source).equals("true");
    }

    Vec2 vec(String field) {
        return vecValue(field, -1, required(field));
    }

    Vec2 vec(String field, Vec2 fallback) {
        Node value = optional(field);
        return value == null ? fallback : vecValue(field, -1, value);
    }

    /** Each element of an array field read by {@code reader}; an absent field gives an empty list. */
    <T> List<T> list(String field, boolean required, Function<Element, T> reader) {
        Node value = required ? required(field) : optional(field);
        List<T> result = new ArrayList<>();
        if (value == null) {
            return result;
        }
        if (value.kind != Node.Kind.ARRAY) {
            throw error(file, value, pathOf(field) + " must be an array but was " + value.kind.description);
        }
        for (int i = 0; i < value.size(); i++) {
            result.add(reader.apply(new Element(field, i, value.item(i))));
        }
        return result;
    }

    /** Rejects any field that no read asked for, naming the fields that are allowed here. */
    void finish() {
        for (int i = 0; i < node.fieldCount(); i++) {
            boolean wasAsked = i < MASKED_FIELDS ? (asked & (1L << i)) != 0 : expected.contains(node.name(i));
            if (!wasAsked) {
                long key = source.keyOf(node.offset, node.line, node.column, node.name(i));
                throw new FormatException(file, (int) (key >>> 32), (int) key, "unknown field " + Echo.quote(node.name(i))
                        + " in " + nameOf(path()) + ", expected one of " + String.join(", ", expected.names()));
            }
        }
    }

    /** The notice that field {@code field}, present, is spelt as it used to be; {@code current} is the spelling now. */
    OldSpelling oldSpelling(String field, String current) {
        Node at = node.get(field);
        return new OldSpelling(file, at.line, at.column, at.text(source), current);
    }

    /** A failure located at a field of this object (or at the object if the field is absent). */
    FormatException fail(String field, String detail) {
        Node at = node.get(field);
        return error(file, at == null ? node : at, detail);
    }

    FormatException fail(String detail) {
        return error(file, node, detail);
    }

    /** One element of an array field, with its path and reads like those of a field. */
    final class Element {
        private final String field;
        private final int index;
        final Node node;

        Element(String field, int index, Node node) {
            this.field = field;
            this.index = index;
            this.node = node;
        }

        String path() {
            return pathOf(field) + "[" + index + "]";
        }

        Fields object() {
            return checked(new Fields(source, Fields.this, field, index, node));
        }

        Vec2 vec() {
            return vecValue(field, index, node);
        }

        String string() {
            return stringValue(field, index, node);
        }

        FormatException fail(String detail) {
            return error(file, node, detail);
        }
    }

    /**
     * The path of a value for its message: field {@code field} of this object, its item {@code index}
     * when not -1, and that value's coordinate {@code coordinate} when not -1.
     */
    private String pathOf(String field, int index, int coordinate) {
        String path = index < 0 ? pathOf(field) : pathOf(field) + "[" + index + "]";
        return coordinate < 0 ? path : path + "[" + coordinate + "]";
    }

    private String stringValue(String field, int index, Node value) {
        if (value.kind != Node.Kind.STRING) {
            throw error(file, value, pathOf(field, index, -1) + " must be a string but was " + value.shown(source));
        }
        return value.text(source);
    }

    private double numberValue(String field, int index, int coordinate, Node value) {
        if (value.kind != Node.Kind.NUMBER) {
            throw error(file, value, pathOf(field, index, coordinate) + " must be a number but was " + value.shown(source));
        }
        if (!Double.isFinite(value.number)) {
            throw error(file, value, pathOf(field, index, coordinate) + " must be a finite number but was " + value.text(source));
        }
        return value.number;
    }

    private int integerValue(String field, Node value, long min, long max) {
        double x = numberValue(field, -1, -1, value);
        if (!value.integral) {
            throw error(file, value, pathOf(field) + " must be a whole number but was " + value.text(source));
        }
        if (x < min || x > max) {
            throw error(file, value, pathOf(field) + " must be from " + min + " to " + max + " but was "
                    + Echo.cut(value.text(source)));
        }
        return (int) x;
    }

    private Vec2 vecValue(String field, int index, Node value) {
        if (value.kind != Node.Kind.ARRAY || value.size() != 2) {
            String found = value.kind == Node.Kind.ARRAY ? "an array of " + value.size() : value.shown(source);
            throw error(file, value, pathOf(field, index, -1) + " must be a point [x, y] but was " + found);
        }
        return new Vec2(numberValue(field, index, 0, value.item(0)), numberValue(field, index, 1, value.item(1)));
    }

    private static String nameOf(String path) {
        return path.isEmpty() ? "the top level" : path;
    }

    static FormatException error(String file, Node at, String detail) {
        return new FormatException(file, at.line, at.column, detail);
    }
}
