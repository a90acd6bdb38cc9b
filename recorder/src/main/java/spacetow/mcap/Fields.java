package spacetow.mcap;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;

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
        return Objects.requireNonNull(value, name + " must not be null");
    }

    static byte[] bytes(String name, byte[] value) {
        return Objects.requireNonNull(value, name + " must not be null");
    }

    /** An unmodifiable copy that keeps the given iteration order. */
    static <K, V> Map<K, V> map(String name, Map<K, V> value) {
        Objects.requireNonNull(value, name + " must not be null");
        return Collections.unmodifiableMap(new LinkedHashMap<>(value));
    }
}
