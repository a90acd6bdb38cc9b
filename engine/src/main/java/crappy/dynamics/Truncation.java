package crappy.dynamics;

import crappy.math.DMath;
import java.util.function.DoubleUnaryOperator;

/**
 * The named tension-truncation rules of the connector. A connector takes any
 * {@link DoubleUnaryOperator}; these are the ready-made ones. All are odd functions (compression is
 * truncated like tension) and map 0 to 0.
 */
public final class Truncation {
    private Truncation() {
    }

    /** Always 0: the connector exerts no force (useful to disable one without removing it). */
    public static DoubleUnaryOperator zero() {
        return Zero.INSTANCE;
    }

    /** The identity: plain Hooke's law, unbounded. */
    public static DoubleUnaryOperator none() {
        return None.INSTANCE;
    }

    /** Clamps to [-limit, limit]. */
    public static DoubleUnaryOperator standard(double limit) {
        return new Standard(limit);
    }

    /** limit · tanh(x / limit): smooth, slope 1 at 0, never reaching ±limit. */
    public static DoubleUnaryOperator tanh(double limit) {
        return new Tanh(limit);
    }

    /**
     * Unchanged up to s = safeProportion · limit; beyond it s + (limit - s) · tanh((|x| - s) / (limit - s))
     * with the sign of x. Value and slope (1) are continuous at s, and the result never reaches
     * ±limit. SpaceTow's tow rope uses limit 150, safe proportion 0.75.
     */
    public static DoubleUnaryOperator partialTanh(double limit, double safeProportion) {
        return new PartialTanh(limit, safeProportion);
    }

    static double checkLimit(double limit) {
        if (!(limit > 0.0) || !Double.isFinite(limit)) {
            throw new IllegalArgumentException("truncation limit must be > 0 and finite but was " + limit);
        }
        return limit;
    }

    /** The rule that always returns 0. */
    public enum Zero implements DoubleUnaryOperator {
        INSTANCE;

        @Override
        public double applyAsDouble(double x) {
            return 0.0;
        }
    }

    /** The identity rule. */
    public enum None implements DoubleUnaryOperator {
        INSTANCE;

        @Override
        public double applyAsDouble(double x) {
            return x;
        }
    }

    /** Clamp at ±limit. */
    public record Standard(double limit) implements DoubleUnaryOperator {
        public Standard {
            checkLimit(limit);
        }

        @Override
        public double applyAsDouble(double x) {
            return Math.max(-limit, Math.min(limit, x));
        }
    }

    /** limit · tanh(x / limit). */
    public record Tanh(double limit) implements DoubleUnaryOperator {
        public Tanh {
            checkLimit(limit);
        }

        @Override
        public double applyAsDouble(double x) {
            return limit * DMath.tanh(x / limit);
        }
    }

    /** Linear up to safeProportion · limit, tanh-shaped beyond, bounded by limit. */
    public record PartialTanh(double limit, double safeProportion) implements DoubleUnaryOperator {
        public PartialTanh {
            checkLimit(limit);
            if (!(safeProportion > 0.0 && safeProportion < 1.0)) {
                throw new IllegalArgumentException("truncation safeProportion must be in (0, 1) but was "
                        + safeProportion);
            }
        }

        @Override
        public double applyAsDouble(double x) {
            double safe = safeProportion * limit;
            double magnitude = Math.abs(x);
            if (!(magnitude > safe)) {
                return x;
            }
            double headroom = limit - safe;
            double truncated = safe + headroom * DMath.tanh((magnitude - safe) / headroom);
            return x < 0.0 ? -truncated : truncated;
        }
    }
}
