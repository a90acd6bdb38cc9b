package spacetow.level;

import java.util.function.DoublePredicate;

/** A condition on a number and its wording, e.g. {@code Bound.positive()} reads "> 0". */
record Bound(String text, DoublePredicate test) {
    boolean test(double x) {
        return test.test(x);
    }

    /** Made once: a scene reads these for every body, and a million bodies would make a million of each. */
    private static final Bound POSITIVE = new Bound("> 0", x -> x > 0.0);
    private static final Bound NON_NEGATIVE = new Bound(">= 0", x -> x >= 0.0);
    private static final Bound UNIT = between(0.0, 1.0, "from 0 to 1");

    static Bound positive() {
        return POSITIVE;
    }

    static Bound nonNegative() {
        return NON_NEGATIVE;
    }

    /** From 0 to 1, both included (restitution). */
    static Bound unit() {
        return UNIT;
    }

    static Bound between(double lo, double hi, String text) {
        return new Bound(text, x -> x >= lo && x <= hi);
    }
}
