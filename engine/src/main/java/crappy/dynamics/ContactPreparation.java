package crappy.dynamics;

/**
 * The solver's prepare stage, per contact of a {@link ContactSet}, before any impulse: each
 * body's solver masses, the lever arms crossed with the normal and the tangent and what an impulse
 * along them does to each body, the points' effective masses and approach velocities, the
 * warm-started impulses and the static-friction anchors; and, for the contacts the solver pushes
 * on, the speculative allowances and a two-point contact's 2×2 effective mass. Whatever does not
 * change within a solve is computed here once, so an impulse's dependency chain in the passes is
 * short. Reads the contacts' geometry, the bodies' velocities and poses and the warm-start cache;
 * writes each contact's constraint record, in its place in the colour-ordered
 * {@link ContactConstraints}, and the contacts' approach velocities and anchors.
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

    /**
     * Masses, arms, effective masses, approach velocities, warm start and anchors of contact
     * {@code k}, written into its constraint record.
     */
    static void prepare(ContactSet set, int k, ContactConstraints constraints, WarmStartCache cache) {
        double[] d = constraints.data;
        int base = set.record[k] * ContactConstraints.STRIDE;
        Body a = set.bodyA[k];
        Body b = set.bodyB[k];
        double mA = a.solverInverseMass();
        double mB = b.solverInverseMass();
        double iA = a.solverInverseInertia();
        double iB = b.solverInverseInertia();
        d[base + ContactConstraints.INV_MASS_A] = mA;
        d[base + ContactConstraints.INV_MASS_B] = mB;
        d[base + ContactConstraints.INV_INERTIA_A] = iA;
        d[base + ContactConstraints.INV_INERTIA_B] = iB;
        double nx = set.normalX[k];
        double ny = set.normalY[k];
        d[base + ContactConstraints.NORMAL_X] = nx;
        d[base + ContactConstraints.NORMAL_Y] = ny;
        d[base + ContactConstraints.FRICTION] = set.friction[k];
        d[base + ContactConstraints.SLOP] = set.slop[k];
        // tangent: the normal turned 90° clockwise
        double tx = ny;
        double ty = -nx;
        d[base + ContactConstraints.PUSH_TAX] = mA * tx;
        d[base + ContactConstraints.PUSH_TAY] = mA * ty;
        d[base + ContactConstraints.PUSH_TBX] = mB * tx;
        d[base + ContactConstraints.PUSH_TBY] = mB * ty;
        d[base + ContactConstraints.PUSH_NAX] = mA * nx;
        d[base + ContactConstraints.PUSH_NAY] = mA * ny;
        d[base + ContactConstraints.PUSH_NBX] = mB * nx;
        d[base + ContactConstraints.PUSH_NBY] = mB * ny;
        int first = set.sensorOnly[k] ? -1 : cache.findPair(set.pairKey[k]);
        for (int i = 0; i < set.pointCount[k]; i++) {
            int p = base + ContactConstraints.HEADER + i * ContactConstraints.POINT_STRIDE;
            int q = k * ContactSet.MAX_POINTS + i;
            double rAx = set.rAx[q];
            double rAy = set.rAy[q];
            double rBx = set.rBx[q];
            double rBy = set.rBy[q];
            d[p + ContactConstraints.R_AX] = rAx;
            d[p + ContactConstraints.R_AY] = rAy;
            d[p + ContactConstraints.R_BX] = rBx;
            d[p + ContactConstraints.R_BY] = rBy;
            d[p + ContactConstraints.SEPARATION] = set.separation[q];
            double rnA = rAx * ny - rAy * nx;
            double rnB = rBx * ny - rBy * nx;
            double kn = mA + mB + iA * rnA * rnA + iB * rnB * rnB;
            d[p + ContactConstraints.NORMAL_MASS] = kn > 0.0 ? 1.0 / kn : 0.0;
            double rtA = rAx * ty - rAy * tx;
            double rtB = rBx * ty - rBy * tx;
            double kt = mA + mB + iA * rtA * rtA + iB * rtB * rtB;
            d[p + ContactConstraints.TANGENT_MASS] = kt > 0.0 ? 1.0 / kt : 0.0;
            d[p + ContactConstraints.ARM_TA] = rtA;
            d[p + ContactConstraints.ARM_TB] = rtB;
            d[p + ContactConstraints.ARM_NA] = rnA;
            d[p + ContactConstraints.ARM_NB] = rnB;
            d[p + ContactConstraints.TURN_TA] = iA * rtA;
            d[p + ContactConstraints.TURN_TB] = iB * rtB;
            d[p + ContactConstraints.TURN_NA] = iA * rnA;
            d[p + ContactConstraints.TURN_NB] = iB * rnB;
            set.approachVelocity[q] = relativeVelocityX(a, b, set, q) * nx + relativeVelocityY(a, b, set, q) * ny;
            int entry = first < 0 ? -1 : cache.findPoint(first, set.featureId[q]);
            d[p + ContactConstraints.NORMAL_IMPULSE] = entry >= 0 ? cache.normalImpulse(entry) : 0.0;
            d[p + ContactConstraints.TANGENT_IMPULSE] = entry >= 0 ? cache.tangentImpulse(entry) : 0.0;
            d[p + ContactConstraints.MAX_NORMAL_IMPULSE] = 0.0;
            d[p + ContactConstraints.SLIP] = 0.0;
            if (set.vertexPoint[q]) {
                anchor(set, k, i, p, d, entry, cache);
            }
        }
    }

    /**
     * Static friction anchor: the material points of both bodies at the contact, kept while the
     * contact holds without sliding. Their tangential drift is the slip the velocity passes cannot
     * see (gravity moves a resting body a little inside each integration step); position
     * correction takes it back out, so a box on a slope it should stick to stays put.
     */
    private static void anchor(ContactSet set, int k, int i, int p, double[] d, int entry, WarmStartCache cache) {
        Body a = set.bodyA[k];
        Body b = set.bodyB[k];
        int q = k * ContactSet.MAX_POINTS + i;
        if (entry >= 0 && cache.anchored(entry)) {
            double pax = a.centerX() + a.cos * cache.anchorAx(entry) - a.sin * cache.anchorAy(entry);
            double pay = a.centerY() + a.sin * cache.anchorAx(entry) + a.cos * cache.anchorAy(entry);
            double pbx = b.centerX() + b.cos * cache.anchorBx(entry) - b.sin * cache.anchorBy(entry);
            double pby = b.centerY() + b.sin * cache.anchorBx(entry) + b.cos * cache.anchorBy(entry);
            double slip = (pbx - pax) * set.normalY[k] + (pby - pay) * -set.normalX[k];
            if (Math.abs(slip) <= ContactSolver.ANCHOR_RESET) {
                set.anchorAx[q] = cache.anchorAx(entry);
                set.anchorAy[q] = cache.anchorAy(entry);
                set.anchorBx[q] = cache.anchorBx(entry);
                set.anchorBy[q] = cache.anchorBy(entry);
                d[p + ContactConstraints.SLIP] = slip;
                set.anchored[q] = true;
                return;
            }
        }
        double rAx = set.rAx[q];
        double rAy = set.rAy[q];
        double rBx = set.rBx[q];
        double rBy = set.rBy[q];
        set.anchorAx[q] = a.cos * rAx + a.sin * rAy;
        set.anchorAy[q] = -a.sin * rAx + a.cos * rAy;
        set.anchorBx[q] = b.cos * rBx + b.sin * rBy;
        set.anchorBy[q] = -b.sin * rBx + b.cos * rBy;
        d[p + ContactConstraints.SLIP] = 0.0;
        set.anchored[q] = true;
    }

    /** x of the velocity of B's point minus A's point at point q: (vB + ωB×rB) − (vA + ωA×rA). */
    static double relativeVelocityX(Body a, Body b, ContactSet set, int q) {
        return (b.vx - b.w * set.rBy[q]) - (a.vx - a.w * set.rAy[q]);
    }

    static double relativeVelocityY(Body a, Body b, ContactSet set, int q) {
        return (b.vy + b.w * set.rBx[q]) - (a.vy + a.w * set.rAx[q]);
    }

    /** The speculative allowances and the two-point block of contact {@code k}, which the solver pushes on. */
    static void prepareSolvable(ContactSet set, int k, ContactConstraints constraints, double h,
            double moveFraction) {
        int j = set.record[k];
        for (int i = 0; i < set.pointCount[k]; i++) {
            constraints.data[ContactConstraints.point(j, i) + ContactConstraints.ALLOWANCE] =
                    allowance(set, k, i, h, moveFraction);
        }
        prepareBlock(constraints.data, j, set.pointCount[k]);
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
        int q = k * ContactSet.MAX_POINTS + i;
        double s = set.separation[q];
        if (moveFraction > 0.0) {
            double v0 = set.approachVelocity[q];
            double thisOne = s / (moveFraction * h) - v0;
            double nextOne = ((s + set.slop[k]) / h - moveFraction * v0)
                    / (1.0 + moveFraction);
            double allowed = Math.min(thisOne, nextOne);
            return allowed > 0.0 ? allowed : 0.0;
        }
        return s > 0.0 ? s / h : 0.0;
    }

    /** The 2×2 effective mass of a two-point contact's normal impulses, when well conditioned. */
    private static void prepareBlock(double[] d, int j, int pointCount) {
        int base = j * ContactConstraints.STRIDE;
        d[base + ContactConstraints.BLOCK] = 0.0;
        if (pointCount != 2) {
            return;
        }
        int p1 = ContactConstraints.point(j, 0);
        int p2 = ContactConstraints.point(j, 1);
        double iA = d[base + ContactConstraints.INV_INERTIA_A];
        double iB = d[base + ContactConstraints.INV_INERTIA_B];
        double masses = d[base + ContactConstraints.INV_MASS_A] + d[base + ContactConstraints.INV_MASS_B];
        double a1 = d[p1 + ContactConstraints.ARM_NA];
        double b1 = d[p1 + ContactConstraints.ARM_NB];
        double a2 = d[p2 + ContactConstraints.ARM_NA];
        double b2 = d[p2 + ContactConstraints.ARM_NB];
        double k11 = masses + iA * a1 * a1 + iB * b1 * b1;
        double k22 = masses + iA * a2 * a2 + iB * b2 * b2;
        double k12 = masses + iA * a1 * a2 + iB * b1 * b2;
        double det = k11 * k22 - k12 * k12;
        if (!(k11 * k11 < MAX_BLOCK_CONDITION * det)) {
            return;
        }
        d[base + ContactConstraints.BLOCK] = 1.0;
        d[base + ContactConstraints.K11] = k11;
        d[base + ContactConstraints.K12] = k12;
        d[base + ContactConstraints.K22] = k22;
        d[base + ContactConstraints.M11] = k22 / det;
        d[base + ContactConstraints.M12] = -k12 / det;
        d[base + ContactConstraints.M22] = k11 / det;
    }
}
