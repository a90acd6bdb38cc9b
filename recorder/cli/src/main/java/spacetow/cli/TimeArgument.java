package spacetow.cli;

import java.math.BigDecimal;
import java.math.RoundingMode;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * A time on the command line, the same everywhere: a plain whole number counts updates
 * ({@code --from 600}); a number with a unit is simulated time ({@code --from 12s}, {@code 250ms},
 * {@code 1500us}, {@code 40ns}). Parsed with decimal arithmetic, so {@code 0.1s} is exactly 100 ms.
 */
public final class TimeArgument {
    private static final Pattern FORM = Pattern.compile("(\\d+(?:\\.\\d+)?)(s|ms|us|ns)?");

    private final BigDecimal amount;
    private final String unit;

    private TimeArgument(BigDecimal amount, String unit) {
        this.amount = amount;
        this.unit = unit;
    }

    /** Parses {@code text}, updates or a time, for {@code option}; anything else is bad input naming the forms. */
    public static TimeArgument parse(String option, String text) {
        Matcher m = FORM.matcher(text.trim().toLowerCase(Locale.ROOT));
        if (!m.matches() || (m.group(2) == null && m.group(1).contains("."))) {
            throw new UserInputException(option + " must be a whole number of updates (600) or a time with a unit"
                    + " (12s, 250ms, 1500us, 40ns) but was '" + text + "'");
        }
        return new TimeArgument(new BigDecimal(m.group(1)), m.group(2));
    }

    /** Parses {@code text}, a time with a unit, for {@code option} (where there are no updates to count). */
    public static TimeArgument parseTime(String option, String text) {
        Matcher m = FORM.matcher(text.trim().toLowerCase(Locale.ROOT));
        if (!m.matches() || m.group(2) == null) {
            throw new UserInputException(option + " must be a time with a unit (1.5s, 250ms, 1500us, 40ns) but was '"
                    + text + "'");
        }
        return new TimeArgument(new BigDecimal(m.group(1)), m.group(2));
    }

    /** Whether a unit was given (a time), rather than a count of updates. */
    public boolean hasUnit() {
        return unit != null;
    }

    /** The time in nanoseconds (a unit must have been given), rounded down. */
    public long nanoseconds() {
        int scale = switch (unit) {
            case "s" -> 9;
            case "ms" -> 6;
            case "us" -> 3;
            default -> 0;
        };
        return amount.movePointRight(scale).setScale(0, RoundingMode.DOWN).longValueExact();
    }

    /**
     * The update this names, for a run of {@code deltaT} seconds per update: the count itself, or
     * the first update that ends at or after the time (update k ends at k × deltaT).
     */
    public long update(double deltaT) {
        if (unit == null) {
            return amount.longValueExact();
        }
        double seconds = nanoseconds() / 1e9;
        double updates = seconds / deltaT;
        double nearest = Math.rint(updates);
        // A time that is a whole number of updates up to rounding (12 s at 0.02 s) names that update.
        return (long) (Math.abs(updates - nearest) <= 1e-9 * Math.max(1.0, nearest) ? nearest : Math.ceil(updates));
    }
}
