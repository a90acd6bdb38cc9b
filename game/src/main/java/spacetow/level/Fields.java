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
 */
final class Fields {
    /** Room for the fields of a body, the largest object of a file, so the list is made once. */
    private static final int EXPECTED_FIELDS = 24;

    private final String file;
    private final String path;
    private final Node node;
    /**
     * The fields asked for, each once, in the order first asked: a list, not a hash set, as an
     * object has a few dozen fields at most and a scene a million objects, each with its own.
     */
    private final List<String> expected = new ArrayList<>(EXPECTED_FIELDS);

    private Fields(String file, String path, Node node) {
        this.file = file;
        this.path = path;
        this.node = node;
    }

    /** Reads {@code node}, which must be an object, as the value at {@code path}. */
    static Fields of(String file, String path, Node node) {
        if (node.kind != Node.Kind.OBJECT) {
            throw error(file, node, nameOf(path) + " must be an object but was " + node.kind.description);
        }
        return new Fields(file, path, node);
    }

    String path() {
        return path;
    }

    String pathOf(String field) {
        return path.isEmpty() ? field : path + "." + field;
    }

    boolean has(String field) {
        expect(field);
        return node.has(field);
    }

    private void expect(String field) {
        if (!expected.contains(field)) {
            expected.add(field);
        }
    }

    /** The raw node of a field that must be present. */
    Node required(String field) {
        expect(field);
        Node value = node.get(field);
        if (value == null) {
            throw error(file, node, "missing field " + Echo.quote(field) + " in " + nameOf(path));
        }
        return value;
    }

    /** The raw node of an optional field, or null. */
    Node optional(String field) {
        expect(field);
        return node.get(field);
    }

    Fields object(String field) {
        return of(file, pathOf(field), required(field));
    }

    String string(String field) {
        return stringValue(pathOf(field), required(field));
    }

    String string(String field, String fallback) {
        Node value = optional(field);
        return value == null ? fallback : stringValue(pathOf(field), value);
    }

    double number(String field) {
        return numberValue(pathOf(field), required(field));
    }

    double number(String field, double fallback) {
        Node value = optional(field);
        return value == null ? fallback : numberValue(pathOf(field), value);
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
        double x = numberValue(pathOf(field), value);
        if (!bound.test(x)) {
            throw error(file, value, pathOf(field) + " must be " + bound.text() + " but was " + Echo.cut(value.text));
        }
        return x;
    }

    int integer(String field, int fallback, long min, long max) {
        Node value = optional(field);
        return value == null ? fallback : integerValue(pathOf(field), value, min, max);
    }

    int integer(String field, long min, long max) {
        return integerValue(pathOf(field), required(field), min, max);
    }

    boolean bool(String field, boolean fallback) {
        Node value = optional(field);
        if (value == null) {
            return fallback;
        }
        if (value.kind != Node.Kind.BOOLEAN) {
            throw error(file, value, pathOf(field) + " must be true or false but was " + value.shown());
        }
        return value.text.equals("true");
    }

    Vec2 vec(String field) {
        return vecValue(pathOf(field), required(field));
    }

    Vec2 vec(String field, Vec2 fallback) {
        Node value = optional(field);
        return value == null ? fallback : vecValue(pathOf(field), value);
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
            result.add(reader.apply(new Element(pathOf(field) + "[" + i + "]", value.item(i))));
        }
        return result;
    }

    /** Rejects any field that no read asked for, naming the fields that are allowed here. */
    void finish() {
        for (String name : node.names()) {
            if (!expected.contains(name)) {
                Node key = node.key(name);
                throw error(file, key, "unknown field " + Echo.quote(name) + " in " + nameOf(path)
                        + ", expected one of " + String.join(", ", expected));
            }
        }
    }

    /** The notice that field {@code field}, present, is spelt as it used to be; {@code current} is the spelling now. */
    OldSpelling oldSpelling(String field, String current) {
        Node at = node.get(field);
        return new OldSpelling(file, at.line, at.column, at.text, current);
    }

    /** A failure located at a field of this object (or at the object if the field is absent). */
    FormatException fail(String field, String detail) {
        Node at = node.get(field);
        return error(file, at == null ? node : at, detail);
    }

    FormatException fail(String detail) {
        return error(file, node, detail);
    }

    /** One element of an array, with its path and reads like those of a field. */
    final class Element {
        final String path;
        final Node node;

        Element(String path, Node node) {
            this.path = path;
            this.node = node;
        }

        Fields object() {
            return of(file, path, node);
        }

        Vec2 vec() {
            return vecValue(path, node);
        }

        String string() {
            return stringValue(path, node);
        }

        FormatException fail(String detail) {
            return error(file, node, detail);
        }
    }

    private String stringValue(String at, Node value) {
        if (value.kind != Node.Kind.STRING) {
            throw error(file, value, at + " must be a string but was " + value.shown());
        }
        return value.text;
    }

    private double numberValue(String at, Node value) {
        if (value.kind != Node.Kind.NUMBER) {
            throw error(file, value, at + " must be a number but was " + value.shown());
        }
        if (!Double.isFinite(value.number)) {
            throw error(file, value, at + " must be a finite number but was " + value.text);
        }
        return value.number;
    }

    private int integerValue(String at, Node value, long min, long max) {
        double x = numberValue(at, value);
        if (!value.integral) {
            throw error(file, value, at + " must be a whole number but was " + value.text);
        }
        if (x < min || x > max) {
            throw error(file, value, at + " must be from " + min + " to " + max + " but was " + Echo.cut(value.text));
        }
        return (int) x;
    }

    private Vec2 vecValue(String at, Node value) {
        if (value.kind != Node.Kind.ARRAY || value.size() != 2) {
            String found = value.kind == Node.Kind.ARRAY ? "an array of " + value.size() : value.shown();
            throw error(file, value, at + " must be a point [x, y] but was " + found);
        }
        return new Vec2(numberValue(at + "[0]", value.item(0)), numberValue(at + "[1]", value.item(1)));
    }

    private static String nameOf(String path) {
        return path.isEmpty() ? "the top level" : path;
    }

    static FormatException error(String file, Node at, String detail) {
        return new FormatException(file, at.line, at.column, detail);
    }

    /** A condition on a number and its wording, e.g. {@code Bound.positive()} reads "> 0". */
    record Bound(String text, java.util.function.DoublePredicate test) {
        boolean test(double x) {
            return test.test(x);
        }

        /** Made once: a scene reads these for every body, and a million bodies would make a million of each. */
        private static final Bound POSITIVE = new Bound("> 0", x -> x > 0.0);
        private static final Bound NON_NEGATIVE = new Bound(">= 0", x -> x >= 0.0);
        private static final Bound UNIT = between(0.0, 1.0, "from 0 to 1");

        static Bound positive() {
            return POSITIVE;
        }

        static Bound nonNegative() {
            return NON_NEGATIVE;
        }

        /** From 0 to 1, both included (restitution). */
        static Bound unit() {
            return UNIT;
        }

        static Bound between(double lo, double hi, String text) {
            return new Bound(text, x -> x >= lo && x <= hi);
        }
    }
}
