package crappy.dynamics;

import static crappy.dynamics.SoftConstraints.ANCHOR;
import static crappy.dynamics.SoftConstraints.APPROACH;
import static crappy.dynamics.SoftConstraints.ARM_NA;
import static crappy.dynamics.SoftConstraints.ARM_NB;
import static crappy.dynamics.SoftConstraints.ARM_TA;
import static crappy.dynamics.SoftConstraints.ARM_TB;
import static crappy.dynamics.SoftConstraints.BOUNCY;
import static crappy.dynamics.SoftConstraints.CURRENT_SEPARATION;
import static crappy.dynamics.SoftConstraints.FLAGS;
import static crappy.dynamics.SoftConstraints.FRICTION;
import static crappy.dynamics.SoftConstraints.HEADER;
import static crappy.dynamics.SoftConstraints.INFO_STRIDE;
import static crappy.dynamics.SoftConstraints.INV_INERTIA_A;
import static crappy.dynamics.SoftConstraints.INV_INERTIA_B;
import static crappy.dynamics.SoftConstraints.INV_MASS_A;
import static crappy.dynamics.SoftConstraints.INV_MASS_B;
import static crappy.dynamics.SoftConstraints.MAX_NORMAL_IMPULSE;
import static crappy.dynamics.SoftConstraints.MOVES_A;
import static crappy.dynamics.SoftConstraints.MOVES_B;
import static crappy.dynamics.SoftConstraints.NORMAL_IMPULSE;
import static crappy.dynamics.SoftConstraints.NORMAL_MASS;
import static crappy.dynamics.SoftConstraints.NORMAL_X;
import static crappy.dynamics.SoftConstraints.NORMAL_Y;
import static crappy.dynamics.SoftConstraints.OFFSET;
import static crappy.dynamics.SoftConstraints.PAIRED;
import static crappy.dynamics.SoftConstraints.POINT;
import static crappy.dynamics.SoftConstraints.POINT_COUNT_MASK;
import static crappy.dynamics.SoftConstraints.PUSH_AX;
import static crappy.dynamics.SoftConstraints.PUSH_AY;
import static crappy.dynamics.SoftConstraints.PUSH_BX;
import static crappy.dynamics.SoftConstraints.PUSH_BY;
import static crappy.dynamics.SoftConstraints.RESTITUTION;
import static crappy.dynamics.SoftConstraints.R_AX;
import static crappy.dynamics.SoftConstraints.R_AY;
import static crappy.dynamics.SoftConstraints.R_BX;
import static crappy.dynamics.SoftConstraints.R_BY;
import static crappy.dynamics.SoftConstraints.SEPARATION;
import static crappy.dynamics.SoftConstraints.SLOT_A;
import static crappy.dynamics.SoftConstraints.SLOT_B;
import static crappy.dynamics.SoftConstraints.TANGENT_IMPULSE;
import static crappy.dynamics.SoftConstraints.TURN_NA;
import static crappy.dynamics.SoftConstraints.TURN_NB;
import static crappy.dynamics.SoftConstraints.TURN_TA;
import static crappy.dynamics.SoftConstraints.TURN_TB;
import static crappy.dynamics.SolverBodies.VELOCITY;
import static crappy.dynamics.SolverBodies.VX;
import static crappy.dynamics.SolverBodies.VY;
import static crappy.dynamics.SolverBodies.W;

/**
 * The soft step's warm start and velocity passes over the packed constraints of {@link SoftConstraints}, on the
 * velocities of {@link SolverBodies} ({@link SoftStep}). A pass visits each contact's points:
 * first the normal impulses, point by point, then friction, point by point, clamped by the normal
 * impulse just found. The normal target depends on the point's current separation s, estimated
 * from the narrow phase's separation and both bodies' shift and turn since then
 * ({@link SolverBodies#measureDisplacements}), with the lever arms the narrow phase found held
 * fixed:
 * <ul>
 * <li>s > 0 (apart): the point may close at up to s/h within the sub-step (speculative);</li>
 * <li>s ≤ 0 in a biased pass: a damped spring's impulse, λ = −m·(σ·vₙ + max(σ·β·s, −pushOut))
 * − ι·λ_acc, with the bias rate β = ω/(2ζ + hω), mass scale σ = hω(2ζ + hω)/(1 + hω(2ζ + hω))
 * and impulse scale ι = 1/(1 + hω(2ζ + hω)): the implicit (backward Euler) solution of a
 * spring-damper of angular frequency ω and damping ratio ζ acting on the constraint, which stays
 * stable at any stiffness;</li>
 * <li>s ≤ 0 in a relax pass: rigid, no bias, so the push's velocity is taken back out.</li>
 * </ul>
 * Accumulated impulses are clamped in total (normal ≥ 0, |friction| ≤ μ·normal). A biased pass
 * also keeps each point's fastest approach ({@link SoftConstraints#APPROACH}, the least normal
 * velocity it met before solving): a body that meets a surface within the iteration is bounced
 * at the speed it reached there, not at the smaller one it had when the contacts were found a
 * gap earlier. Reads the contacts' prepared masses and arms; writes their impulses, approaches
 * and the slots' velocities.
 */
final class SoftStepPasses {
    private final ContactSprings springs = new ContactSprings();

    /** The springs for sub-steps of {@code h} ({@link ContactSprings#prepare}), which the constraints are packed with. */
    ContactSprings prepare(SoftStep soft, double h) {
        springs.prepare(soft, h);
        return springs;
    }

    /**
     * Applies every point's warm-started impulses (normal and friction), constraint by
     * constraint: {@link VelocityPasses#warmStart}'s arithmetic on the packed layout.
     */
    static void warmStart(SoftConstraints c, SolverBodies bodies) {
        double[] d = c.data;
        double[] anchors = c.anchors;
        int[] info = c.info;
        double[] v = bodies.v;
        for (int j = 0; j < c.count; j++) {
            int at = j * INFO_STRIDE;
            int sa = info[at + SLOT_A];
            int sb = info[at + SLOT_B];
            int flags = info[at + FLAGS];
            int base = info[at + OFFSET];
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
            int n = flags & POINT_COUNT_MASK;
            for (int i = 0; i < n; i++) {
                int p = base + HEADER + i * POINT;
                double pn = d[p + NORMAL_IMPULSE];
                double pt = d[p + TANGENT_IMPULSE];
                double px = pn * nx + pt * tx;
                double py = pn * ny + pt * ty;
                // −P to A, +P to B at the point, with the torques r × P
                vax -= mA * px;
                vay -= mA * py;
                int r = (j * ContactSet.MAX_POINTS + i) * ANCHOR;
                wa -= iA * (anchors[r + R_AX] * py - anchors[r + R_AY] * px);
                vbx += mB * px;
                vby += mB * py;
                wb += iB * (anchors[r + R_BX] * py - anchors[r + R_BY] * px);
            }
            store(flags, sa, sb, bodies, vax, vay, wa, vbx, vby, wb);
        }
    }

    /** Writes a constraint's two bodies' velocities back to their slots, the movable ones only. */
    static void store(int flags, int sa, int sb, SolverBodies bodies, double vax, double vay, double wa,
            double vbx, double vby, double wb) {
        if ((flags & MOVES_A) != 0) {
            bodies.v[sa * VELOCITY + VX] = vax;
            bodies.v[sa * VELOCITY + VY] = vay;
            bodies.v[sa * VELOCITY + W] = wa;
        }
        if ((flags & MOVES_B) != 0) {
            bodies.v[sb * VELOCITY + VX] = vbx;
            bodies.v[sb * VELOCITY + VY] = vby;
            bodies.v[sb * VELOCITY + W] = wb;
        }
    }

    /**
     * {@code passes} biased passes over the constraints, in order. With {@code moved} (the bodies
     * moved since the separations were last estimated) every point's current separation is
     * estimated first ({@link #estimateSeparations}); the passes read it, since velocity passes
     * move nothing. Without a move since the contacts were found (the first sub-step) the packed
     * separations are the narrow phase's, which is what the estimate gives at unmoved poses.
     */
    void solve(SoftConstraints c, SolverBodies bodies, int passes, boolean moved) {
        if (moved) {
            estimateSeparations(c, bodies);
        }
        for (int pass = 0; pass < passes; pass++) {
            int j = 0;
            while (j < c.count) {
                if ((c.info[j * INFO_STRIDE + FLAGS] & PAIRED) != 0) {
                    PairedSoftPasses.solvePair(springs, c, j, bodies, true);
                    j += 2;
                } else {
                    solveConstraint(c, j, bodies, true);
                    j++;
                }
            }
        }
    }

    /**
     * The relax pass, after a position integration: one pass without bias, each constraint's
     * separations estimated ({@link #estimateSeparation}) just before it is solved, in the same
     * sweep, and kept for the next sub-step's biased passes (the estimate reads positions only, so
     * where it is made changes no bit).
     */
    void relax(SoftConstraints c, SolverBodies bodies) {
        int j = 0;
        while (j < c.count) {
            estimateSeparation(c, j, bodies);
            if ((c.info[j * INFO_STRIDE + FLAGS] & PAIRED) != 0) {
                estimateSeparation(c, j + 1, bodies);
                PairedSoftPasses.solvePair(springs, c, j, bodies, false);
                j += 2;
            } else {
                solveConstraint(c, j, bodies, false);
                j++;
            }
        }
    }

    private void solveConstraint(SoftConstraints c, int j, SolverBodies bodies, boolean useBias) {
        double[] d = c.data;
        int at = j * INFO_STRIDE;
        int sa = c.info[at + SLOT_A];
        int sb = c.info[at + SLOT_B];
        int flags = c.info[at + FLAGS];
        int base = c.info[at + OFFSET];
        int n = flags & POINT_COUNT_MASK;
        double vax = bodies.v[sa * VELOCITY + VX];
        double vay = bodies.v[sa * VELOCITY + VY];
        double wa = bodies.v[sa * VELOCITY + W];
        double vbx = bodies.v[sb * VELOCITY + VX];
        double vby = bodies.v[sb * VELOCITY + VY];
        double wb = bodies.v[sb * VELOCITY + W];
        double nx = d[base + NORMAL_X];
        double ny = d[base + NORMAL_Y];
        // a normal impulse's push on each body; a tangent impulse's is the same turned to t = (ny, −nx)
        double pax = d[base + PUSH_AX];
        double pay = d[base + PUSH_AY];
        double pbx = d[base + PUSH_BX];
        double pby = d[base + PUSH_BY];
        // only a bouncy contact's fastest approach is ever read (restitution)
        boolean track = useBias && (flags & BOUNCY) != 0;
        for (int i = 0; i < n; i++) {
            int p = base + HEADER + i * POINT;
            double s = d[p + CURRENT_SEPARATION];
            double vn = ((vbx - vax) * nx + (vby - vay) * ny) + (wb * d[p + ARM_NB] - wa * d[p + ARM_NA]);
            double delta = useBias ? springs.biasedDelta(d, base, p, s, vn, track) : springs.relaxedDelta(d, p, s, vn);
            vax -= pax * delta;
            vay -= pay * delta;
            wa -= d[p + TURN_NA] * delta;
            vbx += pbx * delta;
            vby += pby * delta;
            wb += d[p + TURN_NB] * delta;
        }
        double tx = ny;
        double ty = -nx;
        double friction = d[base + FRICTION];
        for (int i = 0; i < n; i++) {
            int p = base + HEADER + i * POINT;
            double vt = ((vbx - vax) * tx + (vby - vay) * ty) + (wb * d[p + ARM_TB] - wa * d[p + ARM_TA]);
            double delta = ContactSprings.tangentDelta(d, p, vt, friction);
            // the tangent push (m·ny, −m·nx): the same products as the normal push, swapped and one negated
            vax -= pay * delta;
            vay += pax * delta;
            wa -= d[p + TURN_TA] * delta;
            vbx += pby * delta;
            vby -= pbx * delta;
            wb += d[p + TURN_TB] * delta;
        }
        store(flags, sa, sb, bodies, vax, vay, wa, vbx, vby, wb);
    }

    /**
     * Every point's separation at the current poses, kept for the passes that follow
     * ({@link SoftConstraints#CURRENT_SEPARATION}): the narrow phase's, plus the relative shift of
     * the centres along the normal and both turns since, each slot's shift and turn read once per
     * constraint. A sweep of its own before the biased passes when there is no relax pass, which
     * otherwise makes it constraint by constraint ({@link #relax}).
     */
    static void estimateSeparations(SoftConstraints c, SolverBodies bodies) {
        for (int j = 0; j < c.count; j++) {
            estimateSeparation(c, j, bodies);
        }
    }

    /** Constraint {@code j}'s points' separations at the current poses (see {@link #estimateSeparations}). */
    private static void estimateSeparation(SoftConstraints c, int j, SolverBodies bodies) {
        double[] d = c.data;
        double[] anchors = c.anchors;
        int[] info = c.info;
        int at = j * INFO_STRIDE;
        int sa = info[at + SLOT_A];
        int sb = info[at + SLOT_B];
        int base = info[at + OFFSET];
        int n = info[at + FLAGS] & POINT_COUNT_MASK;
        double nx = d[base + NORMAL_X];
        double ny = d[base + NORMAL_Y];
        double shift = (bodies.shiftX[sb] - bodies.shiftX[sa]) * nx + (bodies.shiftY[sb] - bodies.shiftY[sa]) * ny;
        double cosA = bodies.turnCosMinusOne[sa];
        double sinA = bodies.turnSin[sa];
        double cosB = bodies.turnCosMinusOne[sb];
        double sinB = bodies.turnSin[sb];
        for (int i = 0; i < n; i++) {
            int p = base + HEADER + i * POINT;
            int r = (j * ContactSet.MAX_POINTS + i) * ANCHOR;
            d[p + CURRENT_SEPARATION] = anchors[r + SEPARATION] + shift
                    + turnedAlongNormal(cosB, sinB, anchors[r + R_BX], anchors[r + R_BY], nx, ny)
                    - turnedAlongNormal(cosA, sinA, anchors[r + R_AX], anchors[r + R_AY], nx, ny);
        }
    }

    /** How far a turn of cos − 1 = {@code c} and sin = {@code sn} moved the anchor (rx, ry) along the normal. */
    private static double turnedAlongNormal(double c, double sn, double rx, double ry, double nx, double ny) {
        return (c * rx - sn * ry) * nx + (sn * rx + c * ry) * ny;
    }

    /**
     * Restitution, once after the last sub-step: every point whose fastest approach was above
     * {@code threshold} and that took a normal impulse gets the normal velocity −e times that
     * approach, through its accumulated impulse (which stays ≥ 0); a
     * two-point contact's points one after the other. Velocities only: the bounce moves the bodies
     * from the next iteration on.
     */
    static void restitution(SoftConstraints c, SolverBodies bodies, double threshold) {
        double[] d = c.data;
        for (int j = 0; j < c.count; j++) {
            int at = j * INFO_STRIDE;
            int flags = c.info[at + FLAGS];
            if ((flags & BOUNCY) == 0) {
                continue;
            }
            int base = c.info[at + OFFSET];
            double e = d[base + RESTITUTION];
            for (int i = 0; i < (flags & POINT_COUNT_MASK); i++) {
                int p = base + HEADER + i * POINT;
                double approach = d[p + APPROACH];
                if (approach > -threshold || d[p + MAX_NORMAL_IMPULSE] == 0.0) {
                    continue;
                }
                bounce(c, j, p, e * approach, bodies);
            }
        }
    }

    /** Point {@code p} of constraint {@code j} driven to the normal velocity −{@code target} through its accumulated impulse. */
    private static void bounce(SoftConstraints c, int j, int p, double target, SolverBodies bodies) {
        double[] d = c.data;
        int at = j * INFO_STRIDE;
        int base = c.info[at + OFFSET];
        int flags = c.info[at + FLAGS];
        int sa = c.info[at + SLOT_A];
        int sb = c.info[at + SLOT_B];
        double[] v = bodies.v;
        double vn = ((v[sb * VELOCITY + VX] - v[sa * VELOCITY + VX]) * d[base + NORMAL_X] + (v[sb * VELOCITY + VY] - v[sa * VELOCITY + VY]) * d[base + NORMAL_Y])
                + (v[sb * VELOCITY + W] * d[p + ARM_NB] - v[sa * VELOCITY + W] * d[p + ARM_NA]);
        double old = d[p + NORMAL_IMPULSE];
        double trial = old - d[p + NORMAL_MASS] * (vn + target);
        double updated = trial <= 0.0 ? 0.0 : trial;
        d[p + NORMAL_IMPULSE] = updated;
        double delta = updated - old;
        if ((flags & MOVES_A) != 0) {
            v[sa * VELOCITY + VX] -= d[base + PUSH_AX] * delta;
            v[sa * VELOCITY + VY] -= d[base + PUSH_AY] * delta;
            v[sa * VELOCITY + W] -= d[p + TURN_NA] * delta;
        }
        if ((flags & MOVES_B) != 0) {
            v[sb * VELOCITY + VX] += d[base + PUSH_BX] * delta;
            v[sb * VELOCITY + VY] += d[base + PUSH_BY] * delta;
            v[sb * VELOCITY + W] += d[p + TURN_NB] * delta;
        }
    }
}
