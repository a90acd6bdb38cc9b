package crappy.dynamics;

import java.util.Arrays;

/**
 * The contact solver's working copy of one iteration's solvable contacts and their bodies: every
 * value the repeated passes read sits in one flat array, contact after contact, and each body's
 * velocity and position-correction displacement in slot-indexed arrays (a slot per body met in
 * this solve). The passes are the solver's hot loops (the same contacts are swept many times per
 * iteration), and reading each point's lever arms, masses and impulses from a ContactConstraint's
 * dozen small arrays, and velocities from Body objects, is what made them slow. Whatever does not
 * change within a solve is computed once here: each point's lever arms crossed with the normal and
 * the tangent, each body's inverse mass times those directions and inverse inertia times the
 * arms, the speculative allowances, and a two-point contact's 2×2 effective mass and inverse, so
 * an impulse's dependency chain is short.
 *
 * <p>Use, per solve: {@link #pack} (after prepare), {@link #warmStart}, {@link #velocityPasses},
 * {@link #unpackVelocities}; later {@link #displaceByVelocityChange} when impulses move bodies this
 * iteration, {@link #positionPasses}, then {@link #applyDisplacements}.
 */
final class PackedContacts {
    private static final int MAX_POINTS = ContactConstraint.MAX_POINTS;
    // per contact: masses, normal, friction; then per point the values below
    private static final int INV_MASS_A = 0;
    private static final int INV_MASS_B = 1;
    private static final int INV_INERTIA_A = 2;
    private static final int INV_INERTIA_B = 3;
    private static final int NORMAL_X = 4;
    private static final int NORMAL_Y = 5;
    private static final int FRICTION = 6;
    private static final int SLOP = 7;
    /** Inverse mass times the tangent and normal components, per body: an impulse's push. */
    private static final int PUSH_TAX = 8;
    private static final int PUSH_TAY = 9;
    private static final int PUSH_TBX = 10;
    private static final int PUSH_TBY = 11;
    private static final int PUSH_NAX = 12;
    private static final int PUSH_NAY = 13;
    private static final int PUSH_NBX = 14;
    private static final int PUSH_NBY = 15;
    /**
     * Two-point contacts: 1.0 when their normal impulses are solved together, the 2×2 effective
     * mass K (K11, K12, K22) and its inverse (M11, M12, M22).
     */
    private static final int BLOCK = 16;
    private static final int K11 = 17;
    private static final int K12 = 18;
    private static final int K22 = 19;
    private static final int M11 = 20;
    private static final int M12 = 21;
    private static final int M22 = 22;
    private static final int HEADER = 24;
    /**
     * Largest condition number (K11² over det K) at which two points are solved as a block: beyond
     * it the points are nearly redundant (they sit almost on one line through both centres of
     * mass) and the inverse would amplify rounding, so they are solved one after the other.
     */
    private static final double MAX_BLOCK_CONDITION = 1000.0;
    private static final int R_AX = 0;
    private static final int R_AY = 1;
    private static final int R_BX = 2;
    private static final int R_BY = 3;
    private static final int NORMAL_MASS = 4;
    private static final int TANGENT_MASS = 5;
    private static final int NORMAL_IMPULSE = 6;
    private static final int TANGENT_IMPULSE = 7;
    private static final int MAX_NORMAL_IMPULSE = 8;
    private static final int ALLOWANCE = 9;
    private static final int SEPARATION = 10;
    private static final int SLIP = 11;
    /** 1.0 while a static-friction anchor holds (anchored and not sliding), else 0.0. */
    private static final int HOLDING = 12;
    /** Inverse inertia times r × t and r × n for each body: how an impulse along t or n turns it. */
    private static final int TURN_TA = 13;
    private static final int TURN_TB = 14;
    private static final int TURN_NA = 15;
    private static final int TURN_NB = 16;
    /** r × t and r × n for each body: how its spin moves the point along t or n. */
    private static final int ARM_TA = 17;
    private static final int ARM_TB = 18;
    private static final int ARM_NA = 19;
    private static final int ARM_NB = 20;
    private static final int POINT_STRIDE = 21;
    private static final int STRIDE = HEADER + MAX_POINTS * POINT_STRIDE;

    private double[] data = new double[16 * STRIDE];
    /** Per packed contact: its index in the caller's array, slot of A, slot of B, point count. */
    private int[] meta = new int[16 * 4];
    private int count;
    private double[] vx = new double[16];
    private double[] vy = new double[16];
    private double[] w = new double[16];
    private double[] startVx = new double[16];
    private double[] startVy = new double[16];
    private double[] startW = new double[16];
    private double[] dx = new double[16];
    private double[] dy = new double[16];
    private double[] da = new double[16];
    private boolean[] moved = new boolean[16];
    private Body[] slotBodies = new Body[16];
    private int slots;
    /** Slot + 1 of each body id in this solve (0: none yet). */
    private int[] slotById = new int[16];

    /**
     * Copies the solvable contacts of {@code cs[0..n)} and their bodies' current velocities (also
     * kept as the start velocities {@link #displaceByVelocityChange} measures changes from).
     * {@code h} and {@code moveFraction} fix each point's speculative allowance for the solve
     * ({@link ContactSolver#allowance}).
     */
    void pack(ContactConstraint[] cs, int n, int maxBodyId, double h, double moveFraction) {
        ensureIds(maxBodyId + 1);
        count = 0;
        slots = 0;
        for (int k = 0; k < n; k++) {
            ContactConstraint c = cs[k];
            if (ContactSolver.solvable(c)) {
                packContact(k, c, h, moveFraction);
            }
        }
    }

    private void packContact(int index, ContactConstraint c, double h, double moveFraction) {
        if ((count + 1) * STRIDE > data.length) {
            data = Arrays.copyOf(data, 2 * data.length);
            meta = Arrays.copyOf(meta, 2 * meta.length);
        }
        int base = count * STRIDE;
        data[base + INV_MASS_A] = c.invMassA;
        data[base + INV_MASS_B] = c.invMassB;
        data[base + INV_INERTIA_A] = c.invInertiaA;
        data[base + INV_INERTIA_B] = c.invInertiaB;
        data[base + NORMAL_X] = c.nx;
        data[base + NORMAL_Y] = c.ny;
        data[base + FRICTION] = c.friction;
        data[base + SLOP] = c.slop;
        double tx = c.tx();
        double ty = c.ty();
        data[base + PUSH_TAX] = c.invMassA * tx;
        data[base + PUSH_TAY] = c.invMassA * ty;
        data[base + PUSH_TBX] = c.invMassB * tx;
        data[base + PUSH_TBY] = c.invMassB * ty;
        data[base + PUSH_NAX] = c.invMassA * c.nx;
        data[base + PUSH_NAY] = c.invMassA * c.ny;
        data[base + PUSH_NBX] = c.invMassB * c.nx;
        data[base + PUSH_NBY] = c.invMassB * c.ny;
        for (int i = 0; i < c.pointCount; i++) {
            int p = base + HEADER + i * POINT_STRIDE;
            data[p + R_AX] = c.rAx[i];
            data[p + R_AY] = c.rAy[i];
            data[p + R_BX] = c.rBx[i];
            data[p + R_BY] = c.rBy[i];
            data[p + NORMAL_MASS] = c.normalMass[i];
            data[p + TANGENT_MASS] = c.tangentMass[i];
            data[p + NORMAL_IMPULSE] = c.normalImpulse[i];
            data[p + TANGENT_IMPULSE] = c.tangentImpulse[i];
            data[p + MAX_NORMAL_IMPULSE] = c.maxNormalImpulse[i];
            data[p + ALLOWANCE] = ContactSolver.allowance(c, i, h, moveFraction);
            data[p + SEPARATION] = c.separation[i];
            data[p + SLIP] = c.slip[i];
            double armTA = c.rAx[i] * ty - c.rAy[i] * tx;
            double armTB = c.rBx[i] * ty - c.rBy[i] * tx;
            double armNA = c.rAx[i] * c.ny - c.rAy[i] * c.nx;
            double armNB = c.rBx[i] * c.ny - c.rBy[i] * c.nx;
            data[p + ARM_TA] = armTA;
            data[p + ARM_TB] = armTB;
            data[p + ARM_NA] = armNA;
            data[p + ARM_NB] = armNB;
            data[p + TURN_TA] = c.invInertiaA * armTA;
            data[p + TURN_TB] = c.invInertiaB * armTB;
            data[p + TURN_NA] = c.invInertiaA * armNA;
            data[p + TURN_NB] = c.invInertiaB * armNB;
        }
        packBlock(base, c);
        int m = count * 4;
        meta[m] = index;
        meta[m + 1] = slotOf(c.a);
        meta[m + 2] = slotOf(c.b);
        meta[m + 3] = c.pointCount;
        count++;
    }

    /** The 2×2 effective mass of a two-point contact's normal impulses, when well conditioned. */
    private void packBlock(int base, ContactConstraint c) {
        data[base + BLOCK] = 0.0;
        if (c.pointCount != 2) {
            return;
        }
        int p1 = base + HEADER;
        int p2 = p1 + POINT_STRIDE;
        double masses = c.invMassA + c.invMassB;
        double a1 = data[p1 + ARM_NA];
        double b1 = data[p1 + ARM_NB];
        double a2 = data[p2 + ARM_NA];
        double b2 = data[p2 + ARM_NB];
        double k11 = masses + c.invInertiaA * a1 * a1 + c.invInertiaB * b1 * b1;
        double k22 = masses + c.invInertiaA * a2 * a2 + c.invInertiaB * b2 * b2;
        double k12 = masses + c.invInertiaA * a1 * a2 + c.invInertiaB * b1 * b2;
        double det = k11 * k22 - k12 * k12;
        if (!(k11 * k11 < MAX_BLOCK_CONDITION * det)) {
            return;
        }
        data[base + BLOCK] = 1.0;
        data[base + K11] = k11;
        data[base + K12] = k12;
        data[base + K22] = k22;
        data[base + M11] = k22 / det;
        data[base + M12] = -k12 / det;
        data[base + M22] = k11 / det;
    }

    private int slotOf(Body b) {
        int id = b.id();
        int slot = slotById[id] - 1;
        if (slot >= 0) {
            return slot;
        }
        if (slots == vx.length) {
            int cap = 2 * slots;
            vx = Arrays.copyOf(vx, cap);
            vy = Arrays.copyOf(vy, cap);
            w = Arrays.copyOf(w, cap);
            startVx = Arrays.copyOf(startVx, cap);
            startVy = Arrays.copyOf(startVy, cap);
            startW = Arrays.copyOf(startW, cap);
            dx = Arrays.copyOf(dx, cap);
            dy = Arrays.copyOf(dy, cap);
            da = Arrays.copyOf(da, cap);
            moved = Arrays.copyOf(moved, cap);
            slotBodies = Arrays.copyOf(slotBodies, cap);
        }
        slot = slots++;
        slotById[id] = slot + 1;
        slotBodies[slot] = b;
        vx[slot] = b.vx;
        vy[slot] = b.vy;
        w[slot] = b.w;
        startVx[slot] = b.vx;
        startVy[slot] = b.vy;
        startW[slot] = b.w;
        return slot;
    }

    /** Applies every point's warm-started impulses (normal and friction), in contact order. */
    void warmStart() {
        for (int k = 0; k < count; k++) {
            int base = k * STRIDE;
            int sa = meta[k * 4 + 1];
            int sb = meta[k * 4 + 2];
            int n = meta[k * 4 + 3];
            double nx = data[base + NORMAL_X];
            double ny = data[base + NORMAL_Y];
            double tx = ny;
            double ty = -nx;
            for (int i = 0; i < n; i++) {
                int p = base + HEADER + i * POINT_STRIDE;
                double pn = data[p + NORMAL_IMPULSE];
                double pt = data[p + TANGENT_IMPULSE];
                applyImpulse(base, p, sa, sb, pn * nx + pt * tx, pn * ny + pt * ty);
            }
        }
    }

    /** −P to A, +P to B at point p, with the torques r × P. */
    private void applyImpulse(int base, int p, int sa, int sb, double px, double py) {
        double mA = data[base + INV_MASS_A];
        double mB = data[base + INV_MASS_B];
        vx[sa] -= mA * px;
        vy[sa] -= mA * py;
        w[sa] -= data[base + INV_INERTIA_A] * (data[p + R_AX] * py - data[p + R_AY] * px);
        vx[sb] += mB * px;
        vy[sb] += mB * py;
        w[sb] += data[base + INV_INERTIA_B] * (data[p + R_BX] * py - data[p + R_BY] * px);
    }

    /** {@code passes} sweeps over the packed contacts, in contact order. */
    void velocityPasses(int passes) {
        for (int pass = 0; pass < passes; pass++) {
            for (int k = 0; k < count; k++) {
                solveContact(k);
            }
        }
    }

    /**
     * One velocity pass over one contact: friction first, so the normal impulse (the more
     * important) has the last word each pass; a point may approach at up to its allowance.
     */
    private void solveContact(int k) {
        int base = k * STRIDE;
        int sa = meta[k * 4 + 1];
        int sb = meta[k * 4 + 2];
        int n = meta[k * 4 + 3];
        double[] d = data;
        double vax = vx[sa];
        double vay = vy[sa];
        double wa = w[sa];
        double vbx = vx[sb];
        double vby = vy[sb];
        double wb = w[sb];
        double nx = d[base + NORMAL_X];
        double ny = d[base + NORMAL_Y];
        double tx = ny;
        double ty = -nx;
        double friction = d[base + FRICTION];
        for (int i = 0; i < n; i++) {
            int p = base + HEADER + i * POINT_STRIDE;
            double vt = ((vbx - vax) * tx + (vby - vay) * ty) + (wb * d[p + ARM_TB] - wa * d[p + ARM_TA]);
            double maxFriction = friction * d[p + NORMAL_IMPULSE];
            double old = d[p + TANGENT_IMPULSE];
            double updated = clampSymmetric(old - d[p + TANGENT_MASS] * vt, maxFriction);
            d[p + TANGENT_IMPULSE] = updated;
            double delta = updated - old;
            vax -= d[base + PUSH_TAX] * delta;
            vay -= d[base + PUSH_TAY] * delta;
            wa -= d[p + TURN_TA] * delta;
            vbx += d[base + PUSH_TBX] * delta;
            vby += d[base + PUSH_TBY] * delta;
            wb += d[p + TURN_TB] * delta;
        }
        if (d[base + BLOCK] != 0.0) {
            vx[sa] = vax;
            vy[sa] = vay;
            w[sa] = wa;
            vx[sb] = vbx;
            vy[sb] = vby;
            w[sb] = wb;
            solveNormalPair(base, sa, sb);
            return;
        }
        for (int i = 0; i < n; i++) {
            int p = base + HEADER + i * POINT_STRIDE;
            double vn = ((vbx - vax) * nx + (vby - vay) * ny) + (wb * d[p + ARM_NB] - wa * d[p + ARM_NA]);
            double old = d[p + NORMAL_IMPULSE];
            double updated = clampNormal(old - d[p + NORMAL_MASS] * (vn + d[p + ALLOWANCE]));
            d[p + NORMAL_IMPULSE] = updated;
            double most = d[p + MAX_NORMAL_IMPULSE];
            d[p + MAX_NORMAL_IMPULSE] = updated > most ? updated : most;
            double delta = updated - old;
            vax -= d[base + PUSH_NAX] * delta;
            vay -= d[base + PUSH_NAY] * delta;
            wa -= d[p + TURN_NA] * delta;
            vbx += d[base + PUSH_NBX] * delta;
            vby += d[base + PUSH_NBY] * delta;
            wb += d[p + TURN_NB] * delta;
        }
        vx[sa] = vax;
        vy[sa] = vay;
        w[sa] = wa;
        vx[sb] = vbx;
        vy[sb] = vby;
        w[sb] = wb;
    }

    /**
     * Both normal impulses of a two-point contact at once: the accumulated impulses x ≥ 0 that make
     * each point's normal velocity plus allowance w ≥ 0 with x·w = 0 (a 2×2 linear
     * complementarity problem), found by trying the four cases in turn: both points pushing, only
     * the first, only the second, neither. Solving the pair exactly keeps a face contact from
     * rocking between its corners, which point-by-point passes leave half-corrected; the friction
     * impulses are already applied, as for single points.
     */
    private void solveNormalPair(int base, int sa, int sb) {
        double[] d = data;
        int p1 = base + HEADER;
        int p2 = p1 + POINT_STRIDE;
        double nx = d[base + NORMAL_X];
        double ny = d[base + NORMAL_Y];
        double relX = vx[sb] - vx[sa];
        double relY = vy[sb] - vy[sa];
        double wa = w[sa];
        double wb = w[sb];
        double vn1 = (relX * nx + relY * ny) + (wb * d[p1 + ARM_NB] - wa * d[p1 + ARM_NA]);
        double vn2 = (relX * nx + relY * ny) + (wb * d[p2 + ARM_NB] - wa * d[p2 + ARM_NA]);
        double a1 = d[p1 + NORMAL_IMPULSE];
        double a2 = d[p2 + NORMAL_IMPULSE];
        double k12 = d[base + K12];
        // velocities the pair would have with no normal impulse at all, plus the allowances
        double b1 = vn1 + d[p1 + ALLOWANCE] - (d[base + K11] * a1 + k12 * a2);
        double b2 = vn2 + d[p2 + ALLOWANCE] - (k12 * a1 + d[base + K22] * a2);
        double x1 = -(d[base + M11] * b1 + d[base + M12] * b2);
        double x2 = -(d[base + M12] * b1 + d[base + M22] * b2);
        if (!(x1 >= 0.0 && x2 >= 0.0)) {
            x1 = -d[p1 + NORMAL_MASS] * b1;
            x2 = 0.0;
            if (!(x1 >= 0.0 && k12 * x1 + b2 >= 0.0)) {
                x1 = 0.0;
                x2 = -d[p2 + NORMAL_MASS] * b2;
                if (!(x2 >= 0.0 && k12 * x2 + b1 >= 0.0)) {
                    x2 = 0.0;
                    if (!(b1 >= 0.0 && b2 >= 0.0)) {
                        return; // no complementary solution (degenerate input): leave the impulses
                    }
                }
            }
        }
        double d1 = x1 - a1;
        double d2 = x2 - a2;
        double sum = d1 + d2;
        vx[sa] -= d[base + PUSH_NAX] * sum;
        vy[sa] -= d[base + PUSH_NAY] * sum;
        w[sa] = wa - (d[p1 + TURN_NA] * d1 + d[p2 + TURN_NA] * d2);
        vx[sb] += d[base + PUSH_NBX] * sum;
        vy[sb] += d[base + PUSH_NBY] * sum;
        w[sb] = wb + (d[p1 + TURN_NB] * d1 + d[p2 + TURN_NB] * d2);
        d[p1 + NORMAL_IMPULSE] = x1;
        d[p2 + NORMAL_IMPULSE] = x2;
        d[p1 + MAX_NORMAL_IMPULSE] = x1 > d[p1 + MAX_NORMAL_IMPULSE] ? x1 : d[p1 + MAX_NORMAL_IMPULSE];
        d[p2 + MAX_NORMAL_IMPULSE] = x2 > d[p2 + MAX_NORMAL_IMPULSE] ? x2 : d[p2 + MAX_NORMAL_IMPULSE];
    }

    /*
     * The clamps are comparisons rather than Math.min/max: on the hot path a predictable branch is
     * cheaper than the intrinsics' NaN and signed-zero handling. Both give the same bits as
     * Math.max(-limit, Math.min(limit, x)) and Math.max(0.0, x) for every finite input, signed
     * zeros included (NaN only arises in a state the finite check rejects anyway), and the
     * running maximum compares two values that are never negative zero.
     */

    /** Math.max(-limit, Math.min(limit, x)) for limit >= +0.0. */
    static double clampSymmetric(double x, double limit) {
        if (x > limit) {
            return limit;
        }
        double low = -limit;
        return x < low ? low : x;
    }

    /** Math.max(0.0, x): -0.0 and negatives give +0.0, NaN stays NaN. */
    private static double clampNormal(double x) {
        return x <= 0.0 ? 0.0 : x;
    }

    /**
     * Writes the accumulated impulses back to {@code cs} and the velocities back to the bodies.
     * Slots stay assigned for the position stages.
     */
    void unpackVelocities(ContactConstraint[] cs) {
        for (int k = 0; k < count; k++) {
            ContactConstraint c = cs[meta[k * 4]];
            int base = k * STRIDE;
            for (int i = 0; i < c.pointCount; i++) {
                int p = base + HEADER + i * POINT_STRIDE;
                c.normalImpulse[i] = data[p + NORMAL_IMPULSE];
                c.tangentImpulse[i] = data[p + TANGENT_IMPULSE];
                c.maxNormalImpulse[i] = data[p + MAX_NORMAL_IMPULSE];
            }
        }
        for (int s = 0; s < slots; s++) {
            Body b = slotBodies[s];
            b.vx = vx[s];
            b.vy = vy[s];
            b.w = w[s];
        }
    }

    /**
     * {@link ImpulseTiming#THIS_ITERATION}: every body whose velocity the velocity passes changed
     * (read from the bodies, before restitution) is also moved by that change times {@code scale} (= f·H).
     */
    void displaceByVelocityChange(double scale) {
        for (int s = 0; s < slots; s++) {
            Body b = slotBodies[s];
            double ddx = (b.vx - startVx[s]) * scale;
            double ddy = (b.vy - startVy[s]) * scale;
            double dda = (b.w - startW[s]) * scale;
            if (ddx != 0.0 || ddy != 0.0 || dda != 0.0) {
                moved[s] = true;
                dx[s] += ddx;
                dy[s] += ddy;
                da[s] += dda;
            }
        }
    }

    /**
     * Position correction, non-linear Gauss–Seidel style: each pass estimates every point's current
     * separation from the displacements made so far (linearised in the rotation) and moves both
     * bodies apart along the normal by {@code rate} of the penetration beyond the slop, at most
     * {@code maxCorrection}; points whose static-friction anchor holds are moved back along the
     * tangent the same way. Reads each contact's sliding flags, set after the velocity stages.
     */
    void positionPasses(ContactConstraint[] cs, int passes, double rate, double maxCorrection) {
        for (int k = 0; k < count; k++) {
            ContactConstraint c = cs[meta[k * 4]];
            int base = k * STRIDE;
            for (int i = 0; i < c.pointCount; i++) {
                data[base + HEADER + i * POINT_STRIDE + HOLDING] = c.anchored[i] && !c.sliding[i] ? 1.0 : 0.0;
            }
        }
        for (int pass = 0; pass < passes; pass++) {
            for (int k = 0; k < count; k++) {
                correctContact(k, rate, maxCorrection);
            }
        }
    }

    private void correctContact(int k, double rate, double maxCorrection) {
        int base = k * STRIDE;
        int sa = meta[k * 4 + 1];
        int sb = meta[k * 4 + 2];
        int n = meta[k * 4 + 3];
        double[] d = data;
        double nx = d[base + NORMAL_X];
        double ny = d[base + NORMAL_Y];
        double tx = ny;
        double ty = -nx;
        double slop = d[base + SLOP];
        boolean movesA = d[base + INV_MASS_A] != 0.0 || d[base + INV_INERTIA_A] != 0.0;
        boolean movesB = d[base + INV_MASS_B] != 0.0 || d[base + INV_INERTIA_B] != 0.0;
        for (int i = 0; i < n; i++) {
            int p = base + HEADER + i * POINT_STRIDE;
            // relative displacement of the point so far, linearised in the turns
            double relX = dx[sb] - dx[sa];
            double relY = dy[sb] - dy[sa];
            double s = d[p + SEPARATION] + ((relX * nx + relY * ny) + (da[sb] * d[p + ARM_NB] - da[sa] * d[p + ARM_NA]));
            double wanted = rate * (s + slop);
            if (wanted < 0.0) {
                double corr = wanted < -maxCorrection ? -maxCorrection : wanted;
                double lambda = -corr * d[p + NORMAL_MASS];
                displace(base + PUSH_NAX, p + TURN_NA, p + TURN_NB, sa, sb, movesA, movesB, lambda);
            }
            if (d[p + HOLDING] != 0.0) {
                double st = d[p + SLIP] + ((relX * tx + relY * ty) + (da[sb] * d[p + ARM_TB] - da[sa] * d[p + ARM_TA]));
                double corrT = clampSymmetric(rate * st, maxCorrection);
                double lambda = -corrT * d[p + TANGENT_MASS];
                displace(base + PUSH_TAX, p + TURN_TA, p + TURN_TB, sa, sb, movesA, movesB, lambda);
            }
        }
    }

    /**
     * Moves A back and B forward by {@code lambda} along one direction: {@code push} indexes that
     * direction's four inverse-mass components (A x, A y, B x, B y), {@code turnA}/{@code turnB}
     * the matching turns. Bodies that cannot move are left alone (and not marked as moved).
     */
    private void displace(int push, int turnA, int turnB, int sa, int sb, boolean movesA, boolean movesB,
            double lambda) {
        if (movesA) {
            moved[sa] = true;
            dx[sa] -= data[push] * lambda;
            dy[sa] -= data[push + 1] * lambda;
            da[sa] -= data[turnA] * lambda;
        }
        if (movesB) {
            moved[sb] = true;
            dx[sb] += data[push + 2] * lambda;
            dy[sb] += data[push + 3] * lambda;
            da[sb] += data[turnB] * lambda;
        }
    }

    /** Moves every displaced body by its accumulated displacement and releases the slots. */
    void applyDisplacements() {
        for (int s = 0; s < slots; s++) {
            Body b = slotBodies[s];
            if (moved[s]) {
                b.moveBy(dx[s], dy[s], da[s]);
                moved[s] = false;
            }
            dx[s] = 0.0;
            dy[s] = 0.0;
            da[s] = 0.0;
            slotById[b.id()] = 0;
            slotBodies[s] = null;
        }
        slots = 0;
        count = 0;
    }

    private void ensureIds(int n) {
        if (slotById.length < n) {
            slotById = Arrays.copyOf(slotById, Math.max(n, 2 * slotById.length));
        }
    }
}
