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
