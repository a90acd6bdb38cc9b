package crappy.dynamics;

/**
 * The solver's prepare stage, per contact of a {@link ContactSet}, before any impulse: each
 * body's solver masses, the lever arms crossed with the normal and the tangent and what an impulse
 * along them does to each body, the points' effective masses and approach velocities, the
 * warm-started impulses and the static-friction anchors; and, for the contacts the solver pushes
 * on, the speculative allowances and a two-point contact's 2×2 effective mass. Whatever does not
 * change within a solve is computed here once, so an impulse's dependency chain in the passes is
 * short. Reads the contacts' geometry, the bodies' velocities and poses and the warm-start cache;
 * writes the contacts only.
 */
final class ContactPreparation {
    /**
     * Largest condition number (K11² over det K) at which two points are solved as a block: beyond
     * it the points are nearly redundant (they sit almost on one line through both centres of
     * mass) and the inverse would amplify rounding, so they are solved one after the other.
     */
    private static final double MAX_BLOCK_CONDITION = 1000.0;

    private ContactPreparation() {
    }

    /** Masses, arms, effective masses, approach velocities, warm start and anchors of contact {@code k}. */
    static void prepare(ContactSet set, int k, WarmStartCache cache) {
        double[] d = set.data;
        int base = k * ContactSet.STRIDE;
        Body a = set.bodyA[k];
        Body b = set.bodyB[k];
        double mA = a.solverInverseMass();
        double mB = b.solverInverseMass();
        double iA = a.solverInverseInertia();
        double iB = b.solverInverseInertia();
        d[base + ContactSet.INV_MASS_A] = mA;
        d[base + ContactSet.INV_MASS_B] = mB;
        d[base + ContactSet.INV_INERTIA_A] = iA;
        d[base + ContactSet.INV_INERTIA_B] = iB;
        double nx = d[base + ContactSet.NORMAL_X];
        double ny = d[base + ContactSet.NORMAL_Y];
        // tangent: the normal turned 90° clockwise
        double tx = ny;
        double ty = -nx;
        d[base + ContactSet.PUSH_TAX] = mA * tx;
        d[base + ContactSet.PUSH_TAY] = mA * ty;
        d[base + ContactSet.PUSH_TBX] = mB * tx;
        d[base + ContactSet.PUSH_TBY] = mB * ty;
        d[base + ContactSet.PUSH_NAX] = mA * nx;
        d[base + ContactSet.PUSH_NAY] = mA * ny;
        d[base + ContactSet.PUSH_NBX] = mB * nx;
        d[base + ContactSet.PUSH_NBY] = mB * ny;
        set.movesA[k] = mA != 0.0 || iA != 0.0;
        set.movesB[k] = mB != 0.0 || iB != 0.0;
        int first = set.sensorOnly[k] ? -1 : cache.findPair(set.pairKey[k]);
        for (int i = 0; i < set.pointCount[k]; i++) {
            int p = ContactSet.point(k, i);
            int q = k * ContactSet.MAX_POINTS + i;
            double rAx = d[p + ContactSet.R_AX];
            double rAy = d[p + ContactSet.R_AY];
            double rBx = d[p + ContactSet.R_BX];
            double rBy = d[p + ContactSet.R_BY];
            double rnA = rAx * ny - rAy * nx;
            double rnB = rBx * ny - rBy * nx;
            d[p + ContactSet.NORMAL_MASS] = effectiveMass(mA, mB, iA, iB, rnA, rnB);
            double rtA = rAx * ty - rAy * tx;
            double rtB = rBx * ty - rBy * tx;
            d[p + ContactSet.TANGENT_MASS] = effectiveMass(mA, mB, iA, iB, rtA, rtB);
            d[p + ContactSet.ARM_TA] = rtA;
            d[p + ContactSet.ARM_TB] = rtB;
            d[p + ContactSet.ARM_NA] = rnA;
            d[p + ContactSet.ARM_NB] = rnB;
            d[p + ContactSet.TURN_TA] = iA * rtA;
            d[p + ContactSet.TURN_TB] = iB * rtB;
            d[p + ContactSet.TURN_NA] = iA * rnA;
            d[p + ContactSet.TURN_NB] = iB * rnB;
            set.approachVelocity[q] = relativeVelocityX(a, b, d, p) * nx + relativeVelocityY(a, b, d, p) * ny;
            int entry = cache.findPoint(first, set.featureId[q]);
            if (entry >= 0) {
                d[p + ContactSet.NORMAL_IMPULSE] = cache.normalImpulse(entry);
                d[p + ContactSet.TANGENT_IMPULSE] = cache.tangentImpulse(entry);
            }
            if (set.vertexPoint[q]) {
                anchor(set, k, i, entry, cache);
            }
        }
    }

    /**
     * Contact {@code k}'s solver masses and which of its bodies the solver can move: the part of
     * {@link #prepare} that says whether the contact is solvable, for the soft step, whose
     * solvable contacts are prepared into their constraints ({@link SoftPreparation}).
     */
    static void prepareMasses(ContactSet set, int k) {
        double[] d = set.data;
        int base = k * ContactSet.STRIDE;
        double mA = set.bodyA[k].solverInverseMass();
        double mB = set.bodyB[k].solverInverseMass();
        double iA = set.bodyA[k].solverInverseInertia();
        double iB = set.bodyB[k].solverInverseInertia();
        d[base + ContactSet.INV_MASS_A] = mA;
        d[base + ContactSet.INV_MASS_B] = mB;
        d[base + ContactSet.INV_INERTIA_A] = iA;
        d[base + ContactSet.INV_INERTIA_B] = iB;
        set.movesA[k] = mA != 0.0 || iA != 0.0;
        set.movesB[k] = mB != 0.0 || iB != 0.0;
    }

    /**
     * Static friction anchor: the material points of both bodies at the contact, kept while the
     * contact holds without sliding. Their tangential drift is the slip the velocity passes cannot
     * see (gravity moves a resting body a little inside each integration step); position
     * correction takes it back out, so a box on a slope it should stick to stays put.
     */
    static void anchor(ContactSet set, int k, int i, int entry, WarmStartCache cache) {
        Body a = set.bodyA[k];
        Body b = set.bodyB[k];
        double[] d = set.data;
        int p = ContactSet.point(k, i);
        int q = k * ContactSet.MAX_POINTS + i;
        if (entry >= 0 && cache.anchored(entry)) {
            double pax = a.centerX() + a.cos * cache.anchorAx(entry) - a.sin * cache.anchorAy(entry);
            double pay = a.centerY() + a.sin * cache.anchorAx(entry) + a.cos * cache.anchorAy(entry);
            double pbx = b.centerX() + b.cos * cache.anchorBx(entry) - b.sin * cache.anchorBy(entry);
            double pby = b.centerY() + b.sin * cache.anchorBx(entry) + b.cos * cache.anchorBy(entry);
            int base = k * ContactSet.STRIDE;
            double slip = (pbx - pax) * d[base + ContactSet.NORMAL_Y] + (pby - pay) * -d[base + ContactSet.NORMAL_X];
            if (Math.abs(slip) <= ContactSolver.ANCHOR_RESET) {
                set.anchorAx[q] = cache.anchorAx(entry);
                set.anchorAy[q] = cache.anchorAy(entry);
                set.anchorBx[q] = cache.anchorBx(entry);
                set.anchorBy[q] = cache.anchorBy(entry);
                d[p + ContactSet.SLIP] = slip;
                set.anchored[q] = true;
                return;
            }
        }
        double rAx = d[p + ContactSet.R_AX];
        double rAy = d[p + ContactSet.R_AY];
        double rBx = d[p + ContactSet.R_BX];
        double rBy = d[p + ContactSet.R_BY];
        set.anchorAx[q] = a.cos * rAx + a.sin * rAy;
        set.anchorAy[q] = -a.sin * rAx + a.cos * rAy;
        set.anchorBx[q] = b.cos * rBx + b.sin * rBy;
        set.anchorBy[q] = -b.sin * rBx + b.cos * rBy;
        d[p + ContactSet.SLIP] = 0.0;
        set.anchored[q] = true;
    }

    /**
     * The effective mass of an impulse along a direction whose arms (r × direction) are
     * {@code armA} and {@code armB}: 1 / (mA + mB + iA·armA² + iB·armB²), or 0 when nothing can move.
     */
    static double effectiveMass(double mA, double mB, double iA, double iB, double armA, double armB) {
        double k = mA + mB + iA * armA * armA + iB * armB * armB;
        return k > 0.0 ? 1.0 / k : 0.0;
    }

    /** x of the velocity of B's point minus A's point at the point at p: (vB + ωB×rB) − (vA + ωA×rA). */
    static double relativeVelocityX(Body a, Body b, double[] d, int p) {
        return (b.vx - b.w * d[p + ContactSet.R_BY]) - (a.vx - a.w * d[p + ContactSet.R_AY]);
    }

    static double relativeVelocityY(Body a, Body b, double[] d, int p) {
        return (b.vy + b.w * d[p + ContactSet.R_BX]) - (a.vy + a.w * d[p + ContactSet.R_AX]);
    }

    /** The speculative allowances and the two-point block of contact {@code k}, which the solver pushes on. */
    static void prepareSolvable(ContactSet set, int k, double h, double moveFraction) {
        for (int i = 0; i < set.pointCount[k]; i++) {
            set.data[ContactSet.point(k, i) + ContactSet.ALLOWANCE] = allowance(set, k, i, h, moveFraction);
        }
        prepareBlock(set, k);
    }

    /**
     * The speculative allowance: how fast point i may still approach. With NEXT_ITERATION (fraction
     * f = 0): a gap s may close at up to s/h over the next iteration's motion, a touching point
     * not at all. When impulses move the bodies this iteration (f > 0), the point was found at s
     * after this iteration's motion, made at the approach velocity v₀ measured before the solve; a
     * velocity v moves it by (v − v₀)·f·h more in this iteration and by v·h in the next. It may
     * approach at up to the smaller of s/(f·h) − v₀ (it ends this iteration no deeper than it is,
     * touching if apart; a resting contact, s = −f·g·h² and v₀ = −g·h, gets 0, so its support
     * cancels the gravity drop exactly) and ((s + slop)/h − f·v₀)/(1 + f) (it ends the next
     * iteration no deeper than the slop, so a fast body cannot cross a thin wall then).
     */
    private static double allowance(ContactSet set, int k, int i, double h, double moveFraction) {
        double s = set.data[ContactSet.point(k, i) + ContactSet.SEPARATION];
        if (moveFraction > 0.0) {
            double v0 = set.approachVelocity[k * ContactSet.MAX_POINTS + i];
            double thisOne = s / (moveFraction * h) - v0;
            double nextOne = ((s + set.data[k * ContactSet.STRIDE + ContactSet.SLOP]) / h - moveFraction * v0)
                    / (1.0 + moveFraction);
            double allowed = Math.min(thisOne, nextOne);
            return allowed > 0.0 ? allowed : 0.0;
        }
        return s > 0.0 ? s / h : 0.0;
    }

    /** The 2×2 effective mass of a two-point contact's normal impulses, when well conditioned. */
    private static void prepareBlock(ContactSet set, int k) {
        double[] d = set.data;
        int base = k * ContactSet.STRIDE;
        d[base + ContactSet.BLOCK] = 0.0;
        if (set.pointCount[k] != 2) {
            return;
        }
        int p1 = ContactSet.point(k, 0);
        int p2 = ContactSet.point(k, 1);
        double iA = d[base + ContactSet.INV_INERTIA_A];
        double iB = d[base + ContactSet.INV_INERTIA_B];
        double masses = d[base + ContactSet.INV_MASS_A] + d[base + ContactSet.INV_MASS_B];
        double a1 = d[p1 + ContactSet.ARM_NA];
        double b1 = d[p1 + ContactSet.ARM_NB];
        double a2 = d[p2 + ContactSet.ARM_NA];
        double b2 = d[p2 + ContactSet.ARM_NB];
        double k11 = masses + iA * a1 * a1 + iB * b1 * b1;
        double k22 = masses + iA * a2 * a2 + iB * b2 * b2;
        double k12 = masses + iA * a1 * a2 + iB * b1 * b2;
        double det = k11 * k22 - k12 * k12;
        if (!(k11 * k11 < MAX_BLOCK_CONDITION * det)) {
            return;
        }
        d[base + ContactSet.BLOCK] = 1.0;
        d[base + ContactSet.K11] = k11;
        d[base + ContactSet.K12] = k12;
        d[base + ContactSet.K22] = k22;
        d[base + ContactSet.M11] = k22 / det;
        d[base + ContactSet.M12] = -k12 / det;
        d[base + ContactSet.M22] = k11 / det;
    }
}
