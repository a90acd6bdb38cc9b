package crappy.geometry;

import crappy.math.Vec2;

/** Argument checks shared by the shapes; every message names the field, the value and the bound. */
final class ShapeChecks {
    private ShapeChecks() {
    }

    static Vec2 finitePoint(String field, Vec2 p) {
        if (p == null) {
            throw new IllegalArgumentException(field + " must not be null");
        }
        if (!p.isFinite()) {
            throw new IllegalArgumentException(field + " must be finite but was " + p);
        }
        return p;
    }

    static double positive(String field, double value) {
        if (!(value > 0.0) || !Double.isFinite(value)) {
            throw new IllegalArgumentException(field + " must be > 0 and finite but was " + value);
        }
        return value;
    }

    static double nonNegative(String field, double value) {
        if (!(value >= 0.0) || !Double.isFinite(value)) {
            throw new IllegalArgumentException(field + " must be >= 0 and finite but was " + value);
        }
        return value;
    }

    static double density(double density) {
        return nonNegative("density", density);
    }

    static void distinct(String startField, Vec2 start, String endField, Vec2 end) {
        if (start.x() == end.x() && start.y() == end.y()) {
            throw new IllegalArgumentException(startField + " and " + endField + " must differ but both were " + start);
        }
    }
}
