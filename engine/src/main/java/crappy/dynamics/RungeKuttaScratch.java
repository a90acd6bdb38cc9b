package crappy.dynamics;

import java.util.Arrays;

/**
 * The Runge-Kutta integrators' scratch state for one sub-step, per moving body (by its index in
 * {@link Dynamics#moving}): the state the sub-step started from and the weighted sum of the
 * slopes k = (v, ω, a, α) taken so far. Owned by the integration stage, not by the bodies: it
 * means nothing between sub-steps. One flat array, a body's twelve values side by side.
 */
final class RungeKuttaScratch {
    private static final int START_CX = 0;
    private static final int START_CY = 1;
    private static final int START_ANGLE = 2;
    private static final int START_VX = 3;
    private static final int START_VY = 4;
    private static final int START_W = 5;
    private static final int SLOPE_CX = 6;
    private static final int SLOPE_CY = 7;
    private static final int SLOPE_ANGLE = 8;
    private static final int SLOPE_VX = 9;
    private static final int SLOPE_VY = 10;
    private static final int SLOPE_W = 11;
    private static final int STRIDE = 12;

    private double[] values = new double[16 * STRIDE];

    /** Makes room for {@code n} bodies. */
    void ensure(int n) {
        if (values.length < n * STRIDE) {
            values = Arrays.copyOf(values, Math.max(n, 2 * values.length / STRIDE) * STRIDE);
        }
    }

    /** Remembers body i's current state as the start of the sub-step and clears its slope sums. */
    void saveStart(int i, Body b) {
        double[] v = values;
        int o = i * STRIDE;
        v[o + START_CX] = b.cx;
        v[o + START_CY] = b.cy;
        v[o + START_ANGLE] = b.angle;
        v[o + START_VX] = b.vx;
        v[o + START_VY] = b.vy;
        v[o + START_W] = b.w;
        v[o + SLOPE_CX] = 0.0;
        v[o + SLOPE_CY] = 0.0;
        v[o + SLOPE_ANGLE] = 0.0;
        v[o + SLOPE_VX] = 0.0;
        v[o + SLOPE_VY] = 0.0;
        v[o + SLOPE_W] = 0.0;
    }

    /** Adds weight · k to body i's slope sums (forces must have been evaluated at the current state). */
    void addSlope(int i, Body b, double weight) {
        double[] v = values;
        int o = i * STRIDE;
        v[o + SLOPE_CX] += weight * b.vx;
        v[o + SLOPE_CY] += weight * b.vy;
        v[o + SLOPE_ANGLE] += weight * b.w;
        v[o + SLOPE_VX] += weight * b.accelerationX();
        v[o + SLOPE_VY] += weight * b.accelerationY();
        v[o + SLOPE_W] += weight * b.angularAcceleration();
    }

    /**
     * Moves body i to start + scale · k, with k taken at its current state (a Runge-Kutta stage).
     * When {@code orientationRead} is false nothing reads this stage's cos and sin (the forces do
     * not depend on the state: no connectors), so they are left to the step's final
     * {@link Body#setAngle}; they are a pure function of the angle's bits, so the result is the same.
     */
    void stepFromStart(int i, Body b, double scale, boolean orientationRead) {
        double[] v = values;
        int o = i * STRIDE;
        double kx = b.vx;
        double ky = b.vy;
        double ka = b.w;
        double kvx = b.accelerationX();
        double kvy = b.accelerationY();
        double kw = b.angularAcceleration();
        b.cx = v[o + START_CX] + scale * kx;
        b.cy = v[o + START_CY] + scale * ky;
        if (orientationRead) {
            b.setAngle(v[o + START_ANGLE] + scale * ka);
        } else {
            b.setAngleLeavingTrig(v[o + START_ANGLE] + scale * ka);
        }
        b.vx = v[o + START_VX] + scale * kvx;
        b.vy = v[o + START_VY] + scale * kvy;
        b.w = v[o + START_W] + scale * kw;
    }

    /** Moves body i to start + scale · (slope sums): the final combination of a Runge-Kutta step. */
    void finishFromSlope(int i, Body b, double scale) {
        double[] v = values;
        int o = i * STRIDE;
        b.cx = v[o + START_CX] + scale * v[o + SLOPE_CX];
        b.cy = v[o + START_CY] + scale * v[o + SLOPE_CY];
        b.setAngle(v[o + START_ANGLE] + scale * v[o + SLOPE_ANGLE]);
        b.vx = v[o + START_VX] + scale * v[o + SLOPE_VX];
        b.vy = v[o + START_VY] + scale * v[o + SLOPE_VY];
        b.w = v[o + START_W] + scale * v[o + SLOPE_W];
    }
}
