package crappy.dynamics;

import crappy.math.DMath;

/**
 * cos θ − 1 and sin θ of the turn a body made within one iteration, for the soft step's
 * separation estimates ({@link SolverBodies#measureDisplacements}), without the cost of the exact
 * functions on every sub-step of every body: for |θ| ≤ 1 rad (the usual case: 60 rad/s at 60
 * iterations a second) their Taylor series to θ⁹, whose error is below |θ|¹⁰/10! ≤ 2.8e-7 of
 * the anchor's length, far below what the estimate is for; beyond, the exact functions. Plain
 * arithmetic, so the same bits on every JVM.
 */
final class SmallTurn {
    private static final double SERIES_LIMIT = 1.0;

    private SmallTurn() {
    }

    static double cosMinusOne(double theta) {
        if (!(Math.abs(theta) <= SERIES_LIMIT)) {
            return DMath.cos(theta) - 1.0;
        }
        double t2 = theta * theta;
        // −θ²/2! + θ⁴/4! − θ⁶/6! + θ⁸/8!, in Horner form
        return t2 * (-1.0 / 2 + t2 * (1.0 / 24 + t2 * (-1.0 / 720 + t2 * (1.0 / 40320))));
    }

    static double sin(double theta) {
        if (!(Math.abs(theta) <= SERIES_LIMIT)) {
            return DMath.sin(theta);
        }
        double t2 = theta * theta;
        // θ − θ³/3! + θ⁵/5! − θ⁷/7! + θ⁹/9!
        return theta * (1.0 + t2 * (-1.0 / 6 + t2 * (1.0 / 120 + t2 * (-1.0 / 5040 + t2 * (1.0 / 362880)))));
    }
}
