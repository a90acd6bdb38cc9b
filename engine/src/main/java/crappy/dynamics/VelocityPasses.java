package crappy.dynamics;

import static crappy.dynamics.ContactSet.ALLOWANCE;
import static crappy.dynamics.ContactSet.ARM_NA;
import static crappy.dynamics.ContactSet.ARM_NB;
import static crappy.dynamics.ContactSet.ARM_TA;
import static crappy.dynamics.ContactSet.ARM_TB;
import static crappy.dynamics.ContactSet.BLOCK;
import static crappy.dynamics.ContactSet.FRICTION;
import static crappy.dynamics.ContactSet.HEADER;
import static crappy.dynamics.ContactSet.INV_INERTIA_A;
import static crappy.dynamics.ContactSet.INV_INERTIA_B;
import static crappy.dynamics.ContactSet.INV_MASS_A;
import static crappy.dynamics.ContactSet.INV_MASS_B;
import static crappy.dynamics.ContactSet.K11;
import static crappy.dynamics.ContactSet.K12;
import static crappy.dynamics.ContactSet.K22;
import static crappy.dynamics.ContactSet.M11;
import static crappy.dynamics.ContactSet.M12;
import static crappy.dynamics.ContactSet.M22;
import static crappy.dynamics.ContactSet.MAX_NORMAL_IMPULSE;
import static crappy.dynamics.ContactSet.NORMAL_IMPULSE;
import static crappy.dynamics.ContactSet.NORMAL_MASS;
import static crappy.dynamics.ContactSet.NORMAL_X;
import static crappy.dynamics.ContactSet.NORMAL_Y;
import static crappy.dynamics.ContactSet.POINT_STRIDE;
import static crappy.dynamics.ContactSet.PUSH_NAX;
import static crappy.dynamics.ContactSet.PUSH_NAY;
import static crappy.dynamics.ContactSet.PUSH_NBX;
import static crappy.dynamics.ContactSet.PUSH_NBY;
import static crappy.dynamics.ContactSet.PUSH_TAX;
import static crappy.dynamics.ContactSet.PUSH_TAY;
import static crappy.dynamics.ContactSet.PUSH_TBX;
import static crappy.dynamics.ContactSet.PUSH_TBY;
import static crappy.dynamics.ContactSet.R_AX;
import static crappy.dynamics.ContactSet.R_AY;
import static crappy.dynamics.ContactSet.R_BX;
import static crappy.dynamics.ContactSet.R_BY;
import static crappy.dynamics.ContactSet.STRIDE;
import static crappy.dynamics.ContactSet.TANGENT_IMPULSE;
import static crappy.dynamics.ContactSet.TANGENT_MASS;
import static crappy.dynamics.ContactSet.TURN_NA;
import static crappy.dynamics.ContactSet.TURN_NB;
import static crappy.dynamics.ContactSet.TURN_TA;
import static crappy.dynamics.ContactSet.TURN_TB;
import static crappy.dynamics.SolverBodies.VELOCITY;
import static crappy.dynamics.SolverBodies.VX;
import static crappy.dynamics.SolverBodies.VY;
import static crappy.dynamics.SolverBodies.W;

/**
 * The solver's velocity stages over the solvable contacts of a {@link ContactSet}, on the
 * velocities of {@link SolverBodies}: warm start, then the sequential-impulse passes (friction
 * point by point, then the normal impulses with speculative allowance, a two-point contact's pair
 * at once). A contact's two bodies' velocities stay in locals from its first read to its one
 * write, and only bodies the solver can move are written ({@link ContactSet#movesA}): an immovable
 * body's velocity would come back unchanged, but writing it would make every contact on one floor
 * wait for the previous one's store. Reads the contacts' prepared masses, arms and allowances;
 * writes their accumulated impulses and the slots' velocities.
 */
final class VelocityPasses {
    private VelocityPasses() {
    }

    /** Applies every point's warm-started impulses (normal and friction), in contact order. */
    static void warmStart(ContactSet set, int[] order, int count, SolverBodies bodies) {
        double[] d = set.data;
        double[] v = bodies.v;
        for (int j = 0; j < count; j++) {
            int k = order[j];
            int base = k * STRIDE;
            int sa = set.slotA[k];
            int sb = set.slotB[k];
            int n = set.pointCount[k];
            double nx = d[base + NORMAL_X];
            double ny = d[base + NORMAL_Y];
            double tx = ny;
            double ty = -nx;
            double mA = d[base + INV_MASS_A];
            double mB = d[base + INV_MASS_B];
            double iA = d[base + INV_INERTIA_A];
            double iB = d[base + INV_INERTIA_B];
            double vax = v[sa * VELOCITY + VX];
            double vay = v[sa * VELOCITY + VY];
            double wa = v[sa * VELOCITY + W];
            double vbx = v[sb * VELOCITY + VX];
            double vby = v[sb * VELOCITY + VY];
            double wb = v[sb * VELOCITY + W];
            for (int i = 0; i < n; i++) {
                int p = base + HEADER + i * POINT_STRIDE;
                double pn = d[p + NORMAL_IMPULSE];
                double pt = d[p + TANGENT_IMPULSE];
                double px = pn * nx + pt * tx;
                double py = pn * ny + pt * ty;
                // −P to A, +P to B at the point, with the torques r × P
                vax -= mA * px;
                vay -= mA * py;
                wa -= iA * (d[p + R_AX] * py - d[p + R_AY] * px);
                vbx += mB * px;
                vby += mB * py;
                wb += iB * (d[p + R_BX] * py - d[p + R_BY] * px);
            }
            store(set, k, bodies, vax, vay, wa, vbx, vby, wb);
        }
    }

    /** {@code passes} sweeps over the contacts {@code order[0..count)}, in that order. */
    static void solve(ContactSet set, int[] order, int count, SolverBodies bodies, int passes) {
        for (int pass = 0; pass < passes; pass++) {
            for (int j = 0; j < count; j++) {
                solveContact(set, order[j], bodies);
            }
        }
    }

    /** Writes a contact's two bodies' velocities back to their slots, the movable ones only. */
    static void store(ContactSet set, int k, SolverBodies bodies, double vax, double vay, double wa,
            double vbx, double vby, double wb) {
        if (set.movesA[k]) {
            int sa = set.slotA[k];
            bodies.v[sa * VELOCITY + VX] = vax;
            bodies.v[sa * VELOCITY + VY] = vay;
            bodies.v[sa * VELOCITY + W] = wa;
        }
        if (set.movesB[k]) {
            int sb = set.slotB[k];
            bodies.v[sb * VELOCITY + VX] = vbx;
            bodies.v[sb * VELOCITY + VY] = vby;
            bodies.v[sb * VELOCITY + W] = wb;
        }
    }

    /**
     * One velocity pass over one contact: friction first, so the normal impulse (the more
     * important) has the last word each pass; a point may approach at up to its allowance.
     */
    private static void solveContact(ContactSet set, int k, SolverBodies bodies) {
        double[] d = set.data;
        int base = k * STRIDE;
        int sa = set.slotA[k];
        int sb = set.slotB[k];
        int n = set.pointCount[k];
        double vax = bodies.v[sa * VELOCITY + VX];
        double vay = bodies.v[sa * VELOCITY + VY];
        double wa = bodies.v[sa * VELOCITY + W];
        double vbx = bodies.v[sb * VELOCITY + VX];
        double vby = bodies.v[sb * VELOCITY + VY];
        double wb = bodies.v[sb * VELOCITY + W];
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
            // the two points' normal impulses together, from the velocities after friction
            int p1 = base + HEADER;
            int p2 = p1 + POINT_STRIDE;
            double relX = vbx - vax;
            double relY = vby - vay;
            double vn1 = (relX * nx + relY * ny) + (wb * d[p1 + ARM_NB] - wa * d[p1 + ARM_NA]);
            double vn2 = (relX * nx + relY * ny) + (wb * d[p2 + ARM_NB] - wa * d[p2 + ARM_NA]);
            double a1 = d[p1 + NORMAL_IMPULSE];
            double a2 = d[p2 + NORMAL_IMPULSE];
            if (solveNormalPair(d, base, p1, p2, vn1, vn2, a1, a2)) {
                double d1 = d[p1 + NORMAL_IMPULSE] - a1;
                double d2 = d[p2 + NORMAL_IMPULSE] - a2;
                double sum = d1 + d2;
                vax -= d[base + PUSH_NAX] * sum;
                vay -= d[base + PUSH_NAY] * sum;
                wa -= d[p1 + TURN_NA] * d1 + d[p2 + TURN_NA] * d2;
                vbx += d[base + PUSH_NBX] * sum;
                vby += d[base + PUSH_NBY] * sum;
                wb += d[p1 + TURN_NB] * d1 + d[p2 + TURN_NB] * d2;
            }
        } else {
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
        }
        store(set, k, bodies, vax, vay, wa, vbx, vby, wb);
    }

    /**
     * Both normal impulses of a two-point contact at once, written over the accumulated ones
     * ({@code a1}, {@code a2}, at normal velocities {@code vn1}, {@code vn2}) with their running
     * maxima; false, writing nothing, when the pair has no complementary solution (degenerate
     * input: the impulses are left as they are). The accumulated impulses x ≥ 0 make each point's
     * normal velocity plus allowance w ≥ 0 with x·w = 0 (a 2×2 linear complementarity problem),
     * found by trying the four cases in turn: both points pushing, only the first, only the second,
     * neither. Solving the pair exactly keeps a face contact from rocking between its corners,
     * which point-by-point passes leave half-corrected; the friction impulses are already applied,
     * as for single points.
     */
    private static boolean solveNormalPair(double[] d, int base, int p1, int p2, double vn1, double vn2, double a1,
            double a2) {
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
                        return false;
                    }
                }
            }
        }
        d[p1 + NORMAL_IMPULSE] = x1;
        d[p2 + NORMAL_IMPULSE] = x2;
        d[p1 + MAX_NORMAL_IMPULSE] = x1 > d[p1 + MAX_NORMAL_IMPULSE] ? x1 : d[p1 + MAX_NORMAL_IMPULSE];
        d[p2 + MAX_NORMAL_IMPULSE] = x2 > d[p2 + MAX_NORMAL_IMPULSE] ? x2 : d[p2 + MAX_NORMAL_IMPULSE];
        return true;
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
}
