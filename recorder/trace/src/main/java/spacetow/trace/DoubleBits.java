package spacetow.trace;

/**
 * Doubles as traces store them: the raw IEEE 754 bit pattern as 16 lowercase hex digits. Exact and
 * independent of the JDK, unlike decimal text ({@code Double.toString} changed between JDK 17 and
 * 19), so comparisons read these and never the human-readable number beside them.
 */
public final class DoubleBits {
    private static final char[] HEX = "0123456789abcdef".toCharArray();

    private DoubleBits() {
    }

    /** The raw bits of {@code value} as 16 lowercase hex digits. */
    public static String hex(double value) {
        return hex64(Double.doubleToRawLongBits(value));
    }

    /** {@code bits} as 16 lowercase hex digits, leading zeros kept. */
    public static String hex64(long bits) {
        // Called for every double of every recorded update, so no intermediate strings.
        char[] digits = new char[16];
        for (int i = 15; i >= 0; i--) {
            digits[i] = HEX[(int) (bits & 0xf)];
            bits >>>= 4;
        }
        return new String(digits);
    }

    /** The double whose raw bits {@code text} spells; {@code where} names the field in the message. */
    public static double parse(String text, String where) {
        return Double.longBitsToDouble(parse64(text, where));
    }

    /** The 64-bit value that 16 hex digits spell. */
    public static long parse64(String text, String where) {
        if (text == null || text.length() != 16) {
            throw new TraceFormatException(where + " must be 16 hex digits but was "
                    + (text == null ? "missing" : "'" + text + "'"));
        }
        try {
            return Long.parseUnsignedLong(text, 16);
        } catch (NumberFormatException e) {
            throw new TraceFormatException(where + " must be 16 hex digits but was '" + text + "'");
        }
    }

    /** "0x3fb999999999999a (0.1)": bits for comparison, the number for a human. */
    public static String describe(double value) {
        return "0x" + hex(value) + " (" + value + ")";
    }
}
