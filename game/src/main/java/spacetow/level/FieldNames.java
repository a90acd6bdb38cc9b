package spacetow.level;

import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * The names of an object's fields in file order, with what finds one fast, shared by every object
 * of a file that has the same names in the same order (a scene's bodies mostly do: the parser
 * keeps the last names it made at each depth, {@link #sameAs}). Never changed once made.
 */
final class FieldNames {
    /** Objects with up to this many fields are searched by a scan; larger ones get a name index. */
    private static final int SCANNED_FIELDS = 8;
    static final FieldNames NONE = new FieldNames(new String[0]);

    private final String[] names;
    /**
     * One bit per name's hash modulo 32: a name whose bit is clear is not among them, so the many
     * asks for absent fields (a body has two dozen, a file sets a few) end without a scan.
     */
    private final int bits;
    /** Name to its place, for objects with many fields; only looked up, never iterated. */
    private final Map<String, Integer> index;

    private FieldNames(String[] names) {
        this.names = names;
        int mask = 0;
        for (String name : names) {
            mask |= bitOf(name);
        }
        this.bits = mask;
        this.index = names.length > SCANNED_FIELDS ? indexOf(names) : null;
    }

    /** {@code names} (distinct, in file order) as shared names: {@code earlier} itself when it holds the same ones. */
    static FieldNames of(List<String> names, FieldNames earlier) {
        return earlier != null && earlier.sameAs(names) ? earlier : new FieldNames(names.toArray(new String[0]));
    }

    private boolean sameAs(List<String> others) {
        if (others.size() != names.length) {
            return false;
        }
        for (int i = 0; i < names.length; i++) {
            if (!names[i].equals(others.get(i))) {
                return false;
            }
        }
        return true;
    }

    int count() {
        return names.length;
    }

    String get(int i) {
        return names[i];
    }

    /** The place of {@code name}, or -1. */
    int find(String name) {
        if ((bits & bitOf(name)) == 0) {
            return -1;
        }
        if (index != null) {
            Integer at = index.get(name);
            return at == null ? -1 : at;
        }
        for (int i = 0; i < names.length; i++) {
            if (names[i].equals(name)) {
                return i;
            }
        }
        return -1;
    }

    private static int bitOf(String name) {
        return 1 << (name.hashCode() & 31);
    }

    private static Map<String, Integer> indexOf(String[] names) {
        Map<String, Integer> index = new TreeMap<>();
        for (int i = 0; i < names.length; i++) {
            index.put(names[i], i);
        }
        return index;
    }
}
