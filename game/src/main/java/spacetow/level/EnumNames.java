package spacetow.level;

import java.util.Locale;

/**
 * The one spelling of enumeration values in files, options and output: kebab-case
 * ({@code SEMI_IMPLICIT_EULER} is {@code semi-implicit-euler}), read case-insensitively. The
 * earlier spellings keep reading for now: the constant's own name in any case
 * ({@code THIS_ITERATION}) and the lower camel case files used to carry ({@code thisIteration}),
 * since all three differ only in case and separators.
 */
public final class EnumNames {
    private EnumNames() {
    }

    /** {@code value} as files and options write it: {@code semi-implicit-euler}. */
    public static String kebab(Enum<?> value) {
        return value.name().toLowerCase(Locale.ROOT).replace('_', '-');
    }

    /** The constant of {@code type} that {@code text} names in any of the accepted spellings; null if none. */
    public static <E extends Enum<E>> E parse(Class<E> type, String text) {
        if (text == null) {
            return null;
        }
        String wanted = squashed(text);
        for (E value : type.getEnumConstants()) {
            if (squashed(value.name()).equals(wanted)) {
                return value;
            }
        }
        return null;
    }

    /** Whether {@code text} names a value in a spelling other than its kebab-case one (a deprecated spelling). */
    public static boolean isOldSpelling(Enum<?> value, String text) {
        return !kebab(value).equalsIgnoreCase(text.trim());
    }

    /** Every value of {@code type} in kebab-case, in declaration order, for "must be one of" messages. */
    public static String names(Class<? extends Enum<?>> type) {
        StringBuilder sb = new StringBuilder();
        for (Enum<?> value : type.getEnumConstants()) {
            sb.append(sb.length() == 0 ? "" : ", ").append(kebab(value));
        }
        return sb.toString();
    }

    /** Lower case without separators: the form in which the accepted spellings of a value agree. */
    private static String squashed(String text) {
        return text.trim().toLowerCase(Locale.ROOT).replace("-", "").replace("_", "");
    }
}
