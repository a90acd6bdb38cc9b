package spacetow.mcap;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

/** Range checks and defensive copies shared by the record constructors. */
final class Fields {
    private Fields() {
    }

    static int u16(String name, int value) {
        if (value < 0 || value > 0xFFFF) {
            throw new IllegalArgumentException(name + " must be in 0..65535 but was " + value);
        }
        return value;
    }

    static long u32(String name, long value) {
        if (value < 0 || value > 0xFFFF_FFFFL) {
            throw new IllegalArgumentException(name + " must be in 0..4294967295 but was " + value);
        }
        return value;
    }

    static String text(String name, String value) {
        return notNull(name, value);
    }

    static byte[] bytes(String name, byte[] value) {
        return notNull(name, value);
    }

    /** An unmodifiable copy that keeps the given iteration order. */
    static <K, V> Map<K, V> map(String name, Map<K, V> value) {
        return Collections.unmodifiableMap(new LinkedHashMap<>(notNull(name, value)));
    }

    /** The message is built only on failure: these checks run for every record decoded. */
    private static <T> T notNull(String name, T value) {
        if (value == null) {
            throw new NullPointerException(name + " must not be null");
        }
        return value;
    }
}
