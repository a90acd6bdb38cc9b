package crappy.dynamics;

import static crappy.dynamics.ContactSet.ARM_NA;
import static crappy.dynamics.ContactSet.ARM_NB;
import static crappy.dynamics.ContactSet.ARM_TA;
import static crappy.dynamics.ContactSet.ARM_TB;
import static crappy.dynamics.ContactSet.CURRENT_SEPARATION;
import static crappy.dynamics.ContactSet.FRICTION;
import static crappy.dynamics.ContactSet.HEADER;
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
import static crappy.dynamics.ContactSet.SEPARATION;
import static crappy.dynamics.ContactSet.STRIDE;
import static crappy.dynamics.ContactSet.TANGENT_IMPULSE;
import static crappy.dynamics.ContactSet.TANGENT_MASS;
import static crappy.dynamics.ContactSet.TURN_NA;
import static crappy.dynamics.ContactSet.TURN_NB;
import static crappy.dynamics.ContactSet.TURN_TA;
import static crappy.dynamics.ContactSet.TURN_TB;

/**
 * The soft step's velocity passes over the solvable contacts of a {@link ContactSet}, on the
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
 * also keeps each point's fastest approach ({@link ContactSet#approachVelocity}, the least normal
 * velocity it met before solving): a body that meets a surface within the iteration is bounced
 * at the speed it reached there, not at the smaller one it had when the contacts were found a
 * gap earlier. Reads the contacts' prepared masses and arms; writes their impulses, approaches
 * and the slots' velocities.
 */
final class SoftStepPasses {
    /** The contact spring is kept below this fraction of the sub-step rate: a stiffer one cannot be resolved by it. */
    private static final double MAX_HERTZ_PER_SUBSTEP_RATE = 0.125;

    private double contactBiasRate;
    private double contactMassScale;
    private double contactImpulseScale;
    private double staticBiasRate;
    private double staticMassScale;
    private double staticImpulseScale;
    private double inverseH;
    private double pushOut;

    /**
     * The springs for sub-steps of {@code h}: {@code soft}'s frequency, capped at an eighth of the
     * sub-step rate, for contacts between two movable bodies; twice that against a body the solver
     * cannot move, so a stack resting on the ground is held stiffer at its base.
     */
    void prepare(SoftStep soft, double h) {
        double hertz = Math.min(soft.contactHertz(), MAX_HERTZ_PER_SUBSTEP_RATE / h);
        double zeta = soft.dampingRatio();
        double omega = 2.0 * Math.PI * hertz;
        double a1 = 2.0 * zeta + h * omega;
        double a2 = h * omega * a1;
        double a3 = 1.0 / (1.0 + a2);
        contactBiasRate = omega / a1;
        contactMassScale = a2 * a3;
        contactImpulseScale = a3;
        double omegaStatic = 2.0 * omega;
        double b1 = 2.0 * zeta + h * omegaStatic;
        double b2 = h * omegaStatic * b1;
        double b3 = 1.0 / (1.0 + b2);
        staticBiasRate = omegaStatic / b1;
        staticMassScale = b2 * b3;
        staticImpulseScale = b3;
        inverseH = 1.0 / h;
        pushOut = soft.pushOutSpeed();
    }

    /**
     * {@code passes} passes over the contacts {@code order[0..count)}, with or without the springs'
     * bias. With {@code moved} (the bodies moved since the last pass: the first pass of a solve and
     * the first after each position integration) the first pass estimates every point's current
     * separation and keeps it ({@link ContactSet#CURRENT_SEPARATION}); the others read it, since
     * velocity passes move nothing.
     */
    void solve(ContactSet set, int[] order, int count, SolverBodies bodies, int passes, boolean useBias, boolean moved) {
        for (int pass = 0; pass < passes; pass++) {
            boolean estimate = moved && pass == 0;
            for (int j = 0; j < count; j++) {
                solveContact(set, order[j], bodies, useBias, estimate);
            }
        }
    }

    private void solveContact(ContactSet set, int k, SolverBodies bodies, boolean useBias, boolean estimate) {
        double[] d = set.data;
        int base = k * STRIDE;
        int sa = set.slotA[k];
        int sb = set.slotB[k];
        int n = set.pointCount[k];
        double vax = bodies.vx[sa];
        double vay = bodies.vy[sa];
        double wa = bodies.w[sa];
        double vbx = bodies.vx[sb];
        double vby = bodies.vy[sb];
        double wb = bodies.w[sb];
        double nx = d[base + NORMAL_X];
        double ny = d[base + NORMAL_Y];
        boolean stiff = !(set.movesA[k] && set.movesB[k]);
        double biasRate = stiff ? staticBiasRate : contactBiasRate;
        double massScale = stiff ? staticMassScale : contactMassScale;
        double impulseScale = stiff ? staticImpulseScale : contactImpulseScale;
        if (estimate) {
            estimateSeparations(set, k, bodies);
        }
        // only a bouncy contact's fastest approach is ever read (restitution)
        boolean track = useBias && set.restitution[k] != 0.0;
        for (int i = 0; i < n; i++) {
            int p = base + HEADER + i * POINT_STRIDE;
            double s = d[p + CURRENT_SEPARATION];
            double bias = 0.0;
            double scale = 1.0;
            double keep = 0.0;
            if (s > 0.0) {
                bias = s * inverseH;
            } else if (useBias) {
                double push = massScale * biasRate * s;
                bias = push < -pushOut ? -pushOut : push;
                scale = massScale;
                keep = impulseScale;
            }
            double vn = ((vbx - vax) * nx + (vby - vay) * ny) + (wb * d[p + ARM_NB] - wa * d[p + ARM_NA]);
            if (track) {
                int q = k * ContactSet.MAX_POINTS + i;
                if (vn < set.approachVelocity[q]) {
                    set.approachVelocity[q] = vn;
                }
            }
            double old = d[p + NORMAL_IMPULSE];
            double trial = old - d[p + NORMAL_MASS] * (scale * vn + bias) - keep * old;
            double updated = trial <= 0.0 ? 0.0 : trial;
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
        double tx = ny;
        double ty = -nx;
        double friction = d[base + FRICTION];
        for (int i = 0; i < n; i++) {
            int p = base + HEADER + i * POINT_STRIDE;
            double vt = ((vbx - vax) * tx + (vby - vay) * ty) + (wb * d[p + ARM_TB] - wa * d[p + ARM_TA]);
            double old = d[p + TANGENT_IMPULSE];
            double updated = VelocityPasses.clampSymmetric(old - d[p + TANGENT_MASS] * vt, friction * d[p + NORMAL_IMPULSE]);
            d[p + TANGENT_IMPULSE] = updated;
            double delta = updated - old;
            vax -= d[base + PUSH_TAX] * delta;
            vay -= d[base + PUSH_TAY] * delta;
            wa -= d[p + TURN_TA] * delta;
            vbx += d[base + PUSH_TBX] * delta;
            vby += d[base + PUSH_TBY] * delta;
            wb += d[p + TURN_TB] * delta;
        }
        VelocityPasses.store(set, k, bodies, vax, vay, wa, vbx, vby, wb);
    }

    /** Each point's separation at the current poses: the narrow phase's, plus the relative shift and turns since. */
    private static void estimateSeparations(ContactSet set, int k, SolverBodies bodies) {
        double[] d = set.data;
        int base = k * STRIDE;
        int sa = set.slotA[k];
        int sb = set.slotB[k];
        double nx = d[base + NORMAL_X];
        double ny = d[base + NORMAL_Y];
        // the relative shift of the centres along the normal, common to every point
        double shift = (bodies.shiftX[sb] - bodies.shiftX[sa]) * nx + (bodies.shiftY[sb] - bodies.shiftY[sa]) * ny;
        for (int i = 0; i < set.pointCount[k]; i++) {
            int p = base + HEADER + i * POINT_STRIDE;
            d[p + CURRENT_SEPARATION] = d[p + SEPARATION] + shift
                    + turnedAlongNormal(bodies, sb, d[p + R_BX], d[p + R_BY], nx, ny)
                    - turnedAlongNormal(bodies, sa, d[p + R_AX], d[p + R_AY], nx, ny);
        }
    }

    /** How far the turn of slot {@code s} since the contacts were found moved the anchor (rx, ry) along the normal. */
    private static double turnedAlongNormal(SolverBodies bodies, int s, double rx, double ry, double nx, double ny) {
        double c = bodies.turnCosMinusOne[s];
        double sn = bodies.turnSin[s];
        return (c * rx - sn * ry) * nx + (sn * rx + c * ry) * ny;
    }

    /**
     * Restitution, once after the last sub-step: every point whose fastest approach was above
     * {@code threshold} and that took a normal impulse gets the normal velocity −e times that
     * approach, through its accumulated impulse (which stays ≥ 0); a
     * two-point contact's points one after the other. Velocities only: the bounce moves the bodies
     * from the next iteration on.
     */
    static void restitution(ContactSet set, int[] order, int count, SolverBodies bodies, double threshold) {
        double[] d = set.data;
        for (int j = 0; j < count; j++) {
            int k = order[j];
            double e = set.restitution[k];
            if (e == 0.0) {
                continue;
            }
            for (int i = 0; i < set.pointCount[k]; i++) {
                int p = ContactSet.point(k, i);
                double approach = set.approachVelocity[k * ContactSet.MAX_POINTS + i];
                if (approach > -threshold || d[p + MAX_NORMAL_IMPULSE] == 0.0) {
                    continue;
                }
                bounce(set, k, p, e * approach, bodies);
            }
        }
    }

    /** Point {@code p} of contact {@code k} driven to the normal velocity −{@code target} through its accumulated impulse. */
    private static void bounce(ContactSet set, int k, int p, double target, SolverBodies bodies) {
        double[] d = set.data;
        int base = k * STRIDE;
        int sa = set.slotA[k];
        int sb = set.slotB[k];
        double[] vx = bodies.vx;
        double[] vy = bodies.vy;
        double[] w = bodies.w;
        double vn = ((vx[sb] - vx[sa]) * d[base + NORMAL_X] + (vy[sb] - vy[sa]) * d[base + NORMAL_Y])
                + (w[sb] * d[p + ARM_NB] - w[sa] * d[p + ARM_NA]);
        double old = d[p + NORMAL_IMPULSE];
        double trial = old - d[p + NORMAL_MASS] * (vn + target);
        double updated = trial <= 0.0 ? 0.0 : trial;
        d[p + NORMAL_IMPULSE] = updated;
        double delta = updated - old;
        if (set.movesA[k]) {
            vx[sa] -= d[base + PUSH_NAX] * delta;
            vy[sa] -= d[base + PUSH_NAY] * delta;
            w[sa] -= d[p + TURN_NA] * delta;
        }
        if (set.movesB[k]) {
            vx[sb] += d[base + PUSH_NBX] * delta;
            vy[sb] += d[base + PUSH_NBY] * delta;
            w[sb] += d[p + TURN_NB] * delta;
        }
    }
}
