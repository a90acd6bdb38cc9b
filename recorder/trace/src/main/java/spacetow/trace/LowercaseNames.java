package spacetow.trace;

import java.nio.charset.StandardCharsets;
import java.util.Locale;

/**
 * Each enumeration constant's lowercase name as UTF-8 bytes (the form events carry constants in),
 * computed once per enumeration type, so encoding a constant allocates nothing.
 */
final class LowercaseNames {
    private static final ClassValue<byte[][]> BY_TYPE = new ClassValue<>() {
        @Override
        protected byte[][] computeValue(Class<?> type) {
            Object[] constants = type.getEnumConstants();
            byte[][] names = new byte[constants.length][];
            for (int i = 0; i < constants.length; i++) {
                names[i] = ((Enum<?>) constants[i]).name().toLowerCase(Locale.ROOT).getBytes(StandardCharsets.UTF_8);
            }
            return names;
        }
    };

    private LowercaseNames() {
    }

    static byte[] of(Enum<?> value) {
        return BY_TYPE.get(value.getDeclaringClass())[value.ordinal()];
    }
}
