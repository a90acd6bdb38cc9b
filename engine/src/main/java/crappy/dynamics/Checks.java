package crappy.dynamics;

import crappy.math.Vec2;

/** Argument checks for the dynamics package; every message names the field, the value and the bound. */
final class Checks {
    private Checks() {
    }

    static double finite(String field, double value) {
        if (!Double.isFinite(value)) {
            throw new IllegalArgumentException(field + " must be finite but was " + value);
        }
        return value;
    }

    static Vec2 finite(String field, Vec2 value) {
        if (value == null) {
            throw new IllegalArgumentException(field + " must not be null");
        }
        if (!value.isFinite()) {
            throw new IllegalArgumentException(field + " must be finite but was " + value);
        }
        return value;
    }

    static double nonNegative(String field, double value) {
        if (!(value >= 0.0) || !Double.isFinite(value)) {
            throw new IllegalArgumentException(field + " must be >= 0 and finite but was " + value);
        }
        return value;
    }

    static double positive(String field, double value) {
        if (!(value > 0.0) || !Double.isFinite(value)) {
            throw new IllegalArgumentException(field + " must be > 0 and finite but was " + value);
        }
        return value;
    }

    static <T> T notNull(String field, T value) {
        if (value == null) {
            throw new IllegalArgumentException(field + " must not be null");
        }
        return value;
    }
}
