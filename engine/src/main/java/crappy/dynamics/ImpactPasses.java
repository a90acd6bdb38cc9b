package crappy.dynamics;

import static crappy.dynamics.ContactSet.ALLOWANCE;
import static crappy.dynamics.ContactSet.ARM_NA;
import static crappy.dynamics.ContactSet.ARM_NB;
import static crappy.dynamics.ContactSet.ARM_TA;
import static crappy.dynamics.ContactSet.ARM_TB;
import static crappy.dynamics.ContactSet.BLOCK;
import static crappy.dynamics.ContactSet.FRICTION;
import static crappy.dynamics.ContactSet.HEADER;
import static crappy.dynamics.ContactSet.K11;
import static crappy.dynamics.ContactSet.K12;
import static crappy.dynamics.ContactSet.K22;
import static crappy.dynamics.ContactSet.M11;
import static crappy.dynamics.ContactSet.M12;
import static crappy.dynamics.ContactSet.M22;
import static crappy.dynamics.ContactSet.MAX_NORMAL_IMPULSE;
import static crappy.dynamics.ContactSet.MAX_POINTS;
import static crappy.dynamics.ContactSet.NORMAL_MASS;
import static crappy.dynamics.ContactSet.NORMAL_X;
import static crappy.dynamics.ContactSet.NORMAL_Y;
import static crappy.dynamics.ContactSet.POINT_STRIDE;
import static crappy.dynamics.ContactSet.PUSH_NAX;
import static crappy.dynamics.ContactSet.PUSH_TAX;
import static crappy.dynamics.ContactSet.SEPARATION;
import static crappy.dynamics.ContactSet.STRIDE;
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
 * Restitution as sequential pairwise impacts, on the velocities of {@link SolverBodies}, before
 * the warm start and the velocity passes. A point impacts when it approaches faster than the
 * bounce threshold and would close within the iteration (its normal velocity plus allowance is
 * negative); it then leaves at e times its approach speed at the surface. A contact's impacting
 * points are solved together: a two-point contact's pair as one 2×2 complementarity problem, so a
 * symmetric manifold gets symmetric impulses (no spin from a flat drop) and, with e = 1 and both
 * points pushing, kinetic energy is kept exactly. Friction acts during the impact, bounded by μ
 * times the part of the impact's normal impulse that stops the approach.
 *
 * <p>Sweeps over the contacts repeat, in contact order, until one changes nothing: an impact that
 * sets a body moving into a third one is followed by that impact, so the momentum of a body
 * hitting a touching row travels down the row pair by pair (the sequential-impact model;
 * docs/collision.md, "Restitution").
 *
 * <p>The approach speed at the surface: a point found at gap s (or depth −s) with normal velocity
 * vn under a relative normal acceleration a (gravity and the latched forces, from the force
 * accumulators) reaches the surface at vn² − 2·a·s; leaving it at e times that speed, it is back
 * at the gap at e²·(vn² − 2·a·s) + 2·a·s. So the rebound height does not depend on where inside
 * the iteration the touch fell, for a constant acceleration.
 *
 * <p>Reads the contacts' prepared masses, arms, allowances and separations, the bodies' force
 * accumulators and the slots' velocities; writes the slots' velocities and each point's largest
 * normal impulse (so a bounced contact counts as touching). The impact impulses are not
 * accumulated into the warm-started impulses: the next iteration starts from separating bodies.
 */
final class ImpactPasses {
    /**
     * Sweeps per solve at most: a row of n touching bodies hit at one end needs n − 1 sweeps when
     * the contacts run against the direction of travel, and e < 1 adds re-collisions that die off
     * geometrically; beyond this the remainder is left to the velocity passes (inelastic).
     */
    static final int MAX_SWEEPS = 64;

    /** The contacts with restitution > 0 of this solve, in contact order. */
    private int[] bouncy = new int[16];
    // one contact's points: normal velocity before the impact, target velocity, impulse
    private final double[] vn = new double[MAX_POINTS];
    private final double[] target = new double[MAX_POINTS];
    private final double[] x = new double[MAX_POINTS];

    /**
     * Sweeps the contacts of {@code order[0..count)} with restitution > 0 until none impacts (or
     * {@link #MAX_SWEEPS}); returns whether any did. Contacts without restitution cost one test.
     */
    boolean solve(ContactSet set, int[] order, int count, SolverBodies bodies, double threshold) {
        if (bouncy.length < count) {
            bouncy = new int[Math.max(count, 2 * bouncy.length)];
        }
        int n = 0;
        for (int j = 0; j < count; j++) {
            if (set.restitution[order[j]] > 0.0) {
                bouncy[n++] = order[j];
            }
        }
        boolean any = false;
        for (int sweep = 0; sweep < MAX_SWEEPS && n > 0; sweep++) {
            boolean changed = false;
            for (int j = 0; j < n; j++) {
                changed |= impact(set, bouncy[j], bodies, threshold);
            }
            if (!changed) {
                break;
            }
            any = true;
        }
        return any;
    }

    /** One contact's impact, if any of its points impacts; returns whether it did. */
    private boolean impact(ContactSet set, int k, SolverBodies bodies, double threshold) {
        double[] d = set.data;
        int base = k * STRIDE;
        int n = set.pointCount[k];
        boolean impacting = false;
        for (int i = 0; i < n; i++) {
            int p = base + HEADER + i * POINT_STRIDE;
            vn[i] = normalVelocity(d, base, p, set.slotA[k], set.slotB[k], bodies);
            double allowance = d[p + ALLOWANCE];
            if (vn[i] < -threshold && vn[i] + allowance < 0.0) {
                impacting = true;
                target[i] = reboundSpeed(set, k, i, vn[i]);
            } else {
                target[i] = -allowance;
            }
        }
        if (!impacting) {
            return false;
        }
        boolean block = d[base + BLOCK] != 0.0;
        if (block) {
            pairImpulses(d, base, vn, target, x);
        } else {
            for (int i = 0; i < n; i++) {
                int p = base + HEADER + i * POINT_STRIDE;
                double now = normalVelocity(d, base, p, set.slotA[k], set.slotB[k], bodies);
                double xi = d[p + NORMAL_MASS] * (target[i] - now);
                x[i] = xi > 0.0 ? xi : 0.0;
                applyNormal(d, base, p, set.slotA[k], set.slotB[k], bodies, x[i]);
            }
        }
        boolean pushed = false;
        for (int i = 0; i < n; i++) {
            int p = base + HEADER + i * POINT_STRIDE;
            if (block) {
                applyNormal(d, base, p, set.slotA[k], set.slotB[k], bodies, x[i]);
            }
            pushed |= x[i] > 0.0;
            d[p + MAX_NORMAL_IMPULSE] = x[i] > d[p + MAX_NORMAL_IMPULSE] ? x[i] : d[p + MAX_NORMAL_IMPULSE];
        }
        for (int i = 0; i < n; i++) {
            // Coulomb over the compression only (the share of x that stops the approach), as the
            // velocity passes bound it: more would spin a glancing body faster than its
            // speculative margin, found before the solve, covers
            double swing = target[i] - vn[i];
            double compression = swing > 0.0 && vn[i] < 0.0 ? x[i] * (-vn[i] / swing) : 0.0;
            applyFriction(d, base, base + HEADER + i * POINT_STRIDE, set.slotA[k], set.slotB[k], bodies,
                    d[base + FRICTION] * compression);
        }
        return pushed;
    }

    /**
     * The speed point i of contact k leaves at: e times its approach speed at the surface, carried
     * back to its gap (class comment). a is the relative normal acceleration at the point from the
     * bodies' force accumulators (the rotation's centripetal part left out).
     */
    private static double reboundSpeed(ContactSet set, int k, int i, double vn) {
        double[] d = set.data;
        int base = k * STRIDE;
        int p = base + HEADER + i * POINT_STRIDE;
        Body a = set.bodyA[k];
        Body b = set.bodyB[k];
        double alphaA = a.angularAcceleration();
        double alphaB = b.angularAcceleration();
        double ax = (b.accelerationX() - alphaB * d[p + ContactSet.R_BY])
                - (a.accelerationX() - alphaA * d[p + ContactSet.R_AY]);
        double ay = (b.accelerationY() + alphaB * d[p + ContactSet.R_BX])
                - (a.accelerationY() + alphaA * d[p + ContactSet.R_AX]);
        double accel = ax * d[base + NORMAL_X] + ay * d[base + NORMAL_Y];
        double s = d[p + SEPARATION];
        double e = set.restitution[k];
        double atSurface = vn * vn - 2.0 * accel * s;
        double back = e * e * (atSurface > 0.0 ? atSurface : 0.0) + 2.0 * accel * s;
        return back > 0.0 ? Math.sqrt(back) : 0.0;
    }

    /**
     * The impact impulses x ≥ 0 of a two-point contact from zero: each point's normal velocity
     * vn + (K·x) reaches at least its target, with equality where it pushes; the four cases of the
     * 2×2 complementarity problem in turn, as {@code VelocityPasses} does for resting contact.
     */
    private static void pairImpulses(double[] d, int base, double[] vn, double[] target, double[] x) {
        double b1 = vn[0] - target[0];
        double b2 = vn[1] - target[1];
        double k12 = d[base + K12];
        double x1 = -(d[base + M11] * b1 + d[base + M12] * b2);
        double x2 = -(d[base + M12] * b1 + d[base + M22] * b2);
        if (!(x1 >= 0.0 && x2 >= 0.0)) {
            x1 = -b1 / d[base + K11];
            x2 = 0.0;
            if (!(x1 >= 0.0 && k12 * x1 + b2 >= 0.0)) {
                x1 = 0.0;
                x2 = -b2 / d[base + K22];
                if (!(x2 >= 0.0 && k12 * x2 + b1 >= 0.0)) {
                    x2 = 0.0;
                }
            }
        }
        x[0] = x1;
        x[1] = x2;
    }

    /** Normal velocity of B's point minus A's point at the point at p, from the slots. */
    private static double normalVelocity(double[] d, int base, int p, int sa, int sb, SolverBodies bodies) {
        double relX = bodies.v[sb * VELOCITY + VX] - bodies.v[sa * VELOCITY + VX];
        double relY = bodies.v[sb * VELOCITY + VY] - bodies.v[sa * VELOCITY + VY];
        return (relX * d[base + NORMAL_X] + relY * d[base + NORMAL_Y])
                + (bodies.v[sb * VELOCITY + W] * d[p + ARM_NB] - bodies.v[sa * VELOCITY + W] * d[p + ARM_NA]);
    }

    /** Impulse {@code x} along the normal at the point at p: −P to A, +P to B. */
    private static void applyNormal(double[] d, int base, int p, int sa, int sb, SolverBodies bodies, double x) {
        push(d, base + PUSH_NAX, p + TURN_NA, p + TURN_NB, sa, sb, bodies, x);
    }

    /**
     * Impulse {@code x} along one direction: {@code push} indexes that direction's four
     * inverse-mass components (A x, A y, B x, B y), {@code turnA}/{@code turnB} the matching turns.
     */
    private static void push(double[] d, int push, int turnA, int turnB, int sa, int sb, SolverBodies bodies,
            double x) {
        bodies.v[sa * VELOCITY + VX] -= d[push] * x;
        bodies.v[sa * VELOCITY + VY] -= d[push + 1] * x;
        bodies.v[sa * VELOCITY + W] -= d[turnA] * x;
        bodies.v[sb * VELOCITY + VX] += d[push + 2] * x;
        bodies.v[sb * VELOCITY + VY] += d[push + 3] * x;
        bodies.v[sb * VELOCITY + W] += d[turnB] * x;
    }

    /** The friction impulse that stops the point's sliding, within ±{@code limit}. */
    private static void applyFriction(double[] d, int base, int p, int sa, int sb, SolverBodies bodies,
            double limit) {
        if (!(limit > 0.0)) {
            return;
        }
        double tx = d[base + NORMAL_Y];
        double ty = -d[base + NORMAL_X];
        double vt = ((bodies.v[sb * VELOCITY + VX] - bodies.v[sa * VELOCITY + VX]) * tx + (bodies.v[sb * VELOCITY + VY] - bodies.v[sa * VELOCITY + VY]) * ty)
                + (bodies.v[sb * VELOCITY + W] * d[p + ARM_TB] - bodies.v[sa * VELOCITY + W] * d[p + ARM_TA]);
        double t = VelocityPasses.clampSymmetric(-d[p + TANGENT_MASS] * vt, limit);
        push(d, base + PUSH_TAX, p + TURN_TA, p + TURN_TB, sa, sb, bodies, t);
    }
}
