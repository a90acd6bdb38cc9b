package spacetow.trace.diff;

import java.util.Arrays;
import java.util.List;

/**
 * How close two values must be to count as the same. Exact mode: the same bits. Tolerance mode,
 * per {@link FieldGroup}: {@code |actual - expected| <= absolute + relative * |expected|} (the
 * usual "isclose" rule, so a relative bound still works near zero with an absolute floor). A NaN
 * only matches a NaN with the same bits in either mode.
 */
public final class Tolerance {
    private static final Tolerance EXACT = new Tolerance(null, null);

    private final double[] absolute;
    private final double[] relative;

    private Tolerance(double[] absolute, double[] relative) {
        this.absolute = absolute;
        this.relative = relative;
    }

    /** Bitwise comparison. */
    public static Tolerance exact() {
        return EXACT;
    }

    /** The same bounds for every group. */
    public static Tolerance uniform(double absolute, double relative) {
        Tolerance t = new Tolerance(new double[FieldGroup.values().length], new double[FieldGroup.values().length]);
        Arrays.fill(t.absolute, check("absolute tolerance", absolute));
        Arrays.fill(t.relative, check("relative tolerance", relative));
        return t;
    }

    /**
     * Parses command-line specs, applied in order: {@code [GROUP=]ABS[:REL]}, where GROUP is a
     * {@link FieldGroup#key()} or "all" (the default), e.g. {@code 1e-9}, {@code position=1e-6:1e-9}.
     * Groups no spec names get 0: equal as numbers (so -0.0 matches 0.0), not necessarily as bits.
     * No specs at all: exact mode.
     */
    public static Tolerance parse(List<String> specs) {
        if (specs == null || specs.isEmpty()) {
            return EXACT;
        }
        Tolerance t = uniform(0.0, 0.0);
        for (String spec : specs) {
            int eq = spec.indexOf('=');
            String group = eq < 0 ? "all" : spec.substring(0, eq);
            String bounds = spec.substring(eq + 1);
            int colon = bounds.indexOf(':');
            double abs = number("--tolerance " + spec + ": absolute tolerance", colon < 0 ? bounds : bounds.substring(0, colon));
            double rel = colon < 0 ? 0.0 : number("--tolerance " + spec + ": relative tolerance", bounds.substring(colon + 1));
            if (group.equals("all")) {
                Arrays.fill(t.absolute, abs);
                Arrays.fill(t.relative, rel);
            } else {
                FieldGroup g = FieldGroup.named(group);
                t.absolute[g.ordinal()] = abs;
                t.relative[g.ordinal()] = rel;
            }
        }
        return t;
    }

    private static double number(String what, String text) {
        double value;
        try {
            value = Double.parseDouble(text);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(what + " must be a number >= 0 but was '" + text + "'");
        }
        return check(what, value);
    }

    private static double check(String what, double value) {
        if (!(value >= 0.0) || Double.isInfinite(value)) {
            throw new IllegalArgumentException(what + " must be a finite number >= 0 but was " + value);
        }
        return value;
    }

    public boolean isExact() {
        return absolute == null;
    }

    public double absolute(FieldGroup group) {
        return isExact() ? 0.0 : absolute[group.ordinal()];
    }

    public double relative(FieldGroup group) {
        return isExact() ? 0.0 : relative[group.ordinal()];
    }

    /** Whether {@code actual} counts as {@code expected} for a field of {@code group}. */
    public boolean matches(FieldGroup group, double expected, double actual) {
        if (Double.doubleToRawLongBits(expected) == Double.doubleToRawLongBits(actual)) {
            return true;
        }
        if (isExact() || Double.isNaN(expected) || Double.isNaN(actual)) {
            return false;
        }
        return Math.abs(actual - expected) <= absolute(group) + relative(group) * Math.abs(expected);
    }

    /** The absolute error of {@code actual}: 0 for the same bits, infinite when only one is NaN. */
    static double error(double expected, double actual) {
        if (Double.doubleToRawLongBits(expected) == Double.doubleToRawLongBits(actual)) {
            return 0.0;
        }
        double e = Math.abs(actual - expected);
        return Double.isNaN(e) ? Double.POSITIVE_INFINITY : e;
    }
}
