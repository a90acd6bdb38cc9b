package crappy.dynamics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.math.DMath;
import java.util.function.DoubleUnaryOperator;
import org.junit.jupiter.api.Test;

/** Every named truncation rule at 0, at ±limit and far beyond; partial tanh's smoothness and bound. */
class TruncationTest {
    private static final double LIMIT = 150.0;
    private static final double SAFE = 0.75;
    /** Far beyond any limit: tanh has saturated to 1 in double precision long before this. */
    private static final double FAR = 1e9;

    @Test
    void zeroIsAlwaysZero() {
        DoubleUnaryOperator rule = Truncation.zero();
        for (double x : new double[] {0.0, LIMIT, -LIMIT, FAR, -FAR}) {
            assertEquals(0.0, rule.applyAsDouble(x));
        }
    }

    @Test
    void noneIsTheIdentity() {
        DoubleUnaryOperator rule = Truncation.none();
        for (double x : new double[] {0.0, LIMIT, -LIMIT, FAR, -FAR}) {
            assertEquals(x, rule.applyAsDouble(x));
        }
    }

    @Test
    void standardClampsAtTheLimit() {
        DoubleUnaryOperator rule = Truncation.standard(LIMIT);
        assertEquals(0.0, rule.applyAsDouble(0.0));
        assertEquals(42.0, rule.applyAsDouble(42.0));
        assertEquals(LIMIT, rule.applyAsDouble(LIMIT));
        assertEquals(-LIMIT, rule.applyAsDouble(-LIMIT));
        assertEquals(LIMIT, rule.applyAsDouble(FAR));
        assertEquals(-LIMIT, rule.applyAsDouble(-FAR));
    }

    @Test
    void tanhIsLimitTimesTanhOfXOverLimit() {
        DoubleUnaryOperator rule = Truncation.tanh(LIMIT);
        assertEquals(0.0, rule.applyAsDouble(0.0));
        // At ±limit: limit·tanh(1) = 114.24… exactly as the formula gives.
        assertEquals(LIMIT * DMath.tanh(1.0), rule.applyAsDouble(LIMIT), 0.0);
        assertEquals(-LIMIT * DMath.tanh(1.0), rule.applyAsDouble(-LIMIT), 0.0);
        assertEquals(LIMIT, rule.applyAsDouble(FAR), 0.0);
        assertEquals(-LIMIT, rule.applyAsDouble(-FAR), 0.0);
        // Slope 1 at the origin: tanh(x) = x - x³/3 + …, so at x = 1e-3 the relative deviation is ~1e-11.
        assertEquals(1e-3, rule.applyAsDouble(1e-3), 1e-12);
    }

    @Test
    void partialTanhIsLinearUpToTheSafeLimitAndBoundedBeyond() {
        DoubleUnaryOperator rule = Truncation.partialTanh(LIMIT, SAFE);
        double safe = SAFE * LIMIT;
        assertEquals(0.0, rule.applyAsDouble(0.0));
        assertEquals(100.0, rule.applyAsDouble(100.0));
        assertEquals(safe, rule.applyAsDouble(safe));
        assertEquals(-safe, rule.applyAsDouble(-safe));
        double headroom = LIMIT - safe;
        assertEquals(safe + headroom * DMath.tanh((LIMIT - safe) / headroom), rule.applyAsDouble(LIMIT), 1e-12);
        assertEquals(-rule.applyAsDouble(LIMIT), rule.applyAsDouble(-LIMIT));
        assertTrue(rule.applyAsDouble(LIMIT) < LIMIT);
        // Far beyond, tanh rounds to 1 and the result equals the limit; it never exceeds it.
        assertTrue(rule.applyAsDouble(FAR) <= LIMIT);
        assertTrue(rule.applyAsDouble(-FAR) >= -LIMIT);
        assertEquals(LIMIT, rule.applyAsDouble(FAR), 1e-9);
        for (double x = 0; x < 10 * LIMIT; x += 0.37) {
            assertTrue(Math.abs(rule.applyAsDouble(x)) < LIMIT || x > 5 * LIMIT, "bounded at " + x);
        }
    }

    @Test
    void partialTanhIsContinuousWithContinuousSlopeAtTheSafeLimit() {
        DoubleUnaryOperator rule = Truncation.partialTanh(LIMIT, SAFE);
        double safe = SAFE * LIMIT;
        double eps = 1e-6;
        double below = rule.applyAsDouble(safe - eps);
        double at = rule.applyAsDouble(safe);
        double above = rule.applyAsDouble(safe + eps);
        // Value: a jump would show as a difference far above eps.
        assertEquals(at, below, 2 * eps);
        assertEquals(at, above, 2 * eps);
        // Slope: 1 on the linear side; on the tanh side 1 - tanh²(δ/headroom) ≈ 1 - 3e-17 at δ = 1e-6.
        double slopeBelow = (at - below) / eps;
        double slopeAbove = (above - at) / eps;
        assertEquals(1.0, slopeBelow, 1e-6);
        assertEquals(1.0, slopeAbove, 1e-6);
        // Second finite difference a little further out confirms the slope falls smoothly below 1.
        double slopeFurther = (rule.applyAsDouble(safe + 2 * eps) - above) / eps;
        assertTrue(slopeFurther <= 1.0 + 1e-6);
    }

    @Test
    void rulesAreOdd() {
        for (DoubleUnaryOperator rule : new DoubleUnaryOperator[] {Truncation.standard(LIMIT), Truncation.tanh(LIMIT),
                Truncation.partialTanh(LIMIT, SAFE)}) {
            for (double x : new double[] {1.0, 100.0, 140.0, 1000.0}) {
                assertEquals(-rule.applyAsDouble(x), rule.applyAsDouble(-x), 0.0, rule + " at " + x);
            }
        }
    }

    @Test
    void badLimitsAreRejectedWithTheValue() {
        for (double bad : new double[] {0.0, -1.0, Double.NaN, Double.POSITIVE_INFINITY}) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Truncation.standard(bad));
            assertTrue(e.getMessage().contains("truncation limit") && e.getMessage().contains(String.valueOf(bad)),
                    e.getMessage());
            assertThrows(IllegalArgumentException.class, () -> Truncation.tanh(bad));
            assertThrows(IllegalArgumentException.class, () -> Truncation.partialTanh(bad, SAFE));
        }
        for (double bad : new double[] {0.0, 1.0, -0.5, 1.5, Double.NaN}) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> Truncation.partialTanh(LIMIT, bad));
            assertTrue(e.getMessage().contains("safeProportion"), e.getMessage());
        }
    }
}
