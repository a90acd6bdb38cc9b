package spacetow.trace.diff;

import com.fasterxml.jackson.core.io.NumberOutput;
import java.util.Locale;

/**
 * Numbers in reports. Decimal text through Jackson's shortest-form writer, which prints the same
 * digits on every JDK ({@code Double.toString} changed after JDK 17), so a report reads the same
 * wherever it was made; comparisons never use this text, only bits.
 */
final class Numbers {
    private Numbers() {
    }

    /** Shortest decimal text that reads back as {@code value}. */
    static String decimal(double value) {
        return NumberOutput.toString(value, true);
    }

    /** "0x3fb999999999999a". */
    static String hex(double value) {
        return "0x" + spacetow.trace.DoubleBits.hex(value);
    }

    /**
     * How many representable doubles lie between {@code a} and {@code b} (0 for the same bits, 1
     * for neighbours; +0.0 and -0.0 are 1 apart): the raw bits mapped onto one ordered line, so
     * the distance is a plain subtraction. -1 when either is NaN; saturates at Long.MAX_VALUE.
     */
    static long ulps(double a, double b) {
        if (Double.isNaN(a) || Double.isNaN(b)) {
            return -1;
        }
        long x = ordered(a);
        long y = ordered(b);
        long d = x - y;
        boolean overflow = ((x ^ y) & (x ^ d)) < 0;
        return overflow ? Long.MAX_VALUE : Math.abs(d);
    }

    /** Bits on a line ordered like the doubles: negatives mirrored below the positives, -0.0 just below +0.0. */
    private static long ordered(double v) {
        long bits = Double.doubleToRawLongBits(v);
        return bits < 0 ? -(bits & Long.MAX_VALUE) - 1 : bits;
    }

    /** An error for a table: "0", "1.388e-17", "inf". */
    static String error(double value) {
        if (value == 0.0) {
            return "0";
        }
        if (Double.isInfinite(value)) {
            return "inf";
        }
        return String.format(Locale.ROOT, "%.3e", value);
    }

    /** "6.36 s" (simulated time, to the millisecond). */
    static String seconds(double value) {
        return String.format(Locale.ROOT, "%.3f s", value);
    }
}
