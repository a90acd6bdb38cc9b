package crappy.dynamics;

import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;

/**
 * Sequential-impulse contact solver, run once per iteration on that iteration's contacts.
 *
 * <p>Why it cannot push through an acute corner: every response is an impulse through both bodies'
 * inverse mass and inverse inertia, and static, kinematic and frozen bodies simply have inverse
 * mass 0 — nothing ever overwrites a velocity, so two walls of a V each remove only their own
 * approach and cannot undo each other. Impulses are accumulated per point and clamped in total
 * (normal ≥ 0, |friction| ≤ μ·normal), which makes the repeated passes converge to the resting
 * answer, and they are warm-started from the last iteration.
 *
 * <p>Stages: prepare (masses, approach velocity, warm-start lookup, friction anchors) → pack
 * ({@link PackedContacts}) → warm start → velocity passes (friction point by point, then normal
 * with speculative allowance, a two-point contact's pair at once) → write back → with
 * {@link ImpulseTiming#THIS_ITERATION} the displacement by the velocity change → restitution →
 * store impulses → position correction. Penetration is removed by moving bodies (non-linear Gauss–Seidel
 * on positions), never by adding velocity, so correction adds no kinetic energy; the normal
 * velocity target only ever removes approach. A speculative point (separation s > 0) lets the
 * bodies approach at up to s/h, so a fast body stops exactly at the surface within one iteration
 * instead of passing through (see docs/collision.md).
 */
final class ContactSolver {
    /** Penetration tolerated without correction (m): keeps resting contacts touching, so they do not chatter. */
    static final double LINEAR_SLOP = 0.0005;
    /**
     * A body thinner than LINEAR_SLOP / SLOP_FRACTION (0.01 m of incircle radius) tolerates only this
     * fraction of its own half-thickness: an absolute slop would let a 1 mm box rest half sunk and a
     * 0.5 mm ball rest wholly inside the floor (docs/stability.md, sizes).
     */
    static final double SLOP_FRACTION = 0.05;
    /** Fraction of the remaining penetration removed per position pass. */
    static final double POSITION_RATE = 0.2;
    /** Largest position correction per point per pass (m): deep overlaps are resolved gradually, not explosively. */
    static final double MAX_CORRECTION = 0.01;
    /** Approach speed (m/s) below which a contact does not bounce: resting contacts stay at rest. */
    static final double RESTITUTION_THRESHOLD = 0.05;
    /**
     * The threshold also covers this many times the approach speed gravity builds over one
     * iteration (|g|·H): at few iterations per update a body at rest meets its support at about
     * |g|·H every iteration (0.17 m/s at 60 Hz), which a fixed 0.05 m/s would turn into a bounce
     * every update. At the engine defaults 2·|g|·H is 0.004 m/s, so the fixed value applies.
     */
    static final double RESTING_APPROACH_FACTOR = 2.0;
    /** Static-friction slip (m) beyond which an anchor is dropped as stale. */
    static final double ANCHOR_RESET = 0.01;

    /** {@link #POSITION_RATE}, or the test hook's value ({@link PositionRateHook}), fixed for this world. */
    private final double positionRate = PositionRateHook.value();

    /**
     * The penetration a body tolerates: LINEAR_SLOP, or SLOP_FRACTION of its half-thickness (circle
     * radius, polygon incircle radius) when that is smaller. Edges and lines are walls of no
     * thickness and take LINEAR_SLOP; a pair uses the smaller of its two bodies' values.
     */
    static double slopFor(Shape shape) {
        double halfThickness = Double.POSITIVE_INFINITY;
        if (shape instanceof CircleShape c) {
            halfThickness = c.radius();
        } else if (shape instanceof PolygonShape p) {
            halfThickness = p.incircleRadius();
        }
        return Math.min(LINEAR_SLOP, SLOP_FRACTION * halfThickness);
    }

    private final PackedContacts packed = new PackedContacts();

    /**
     * Reads the contacts' geometry and bodies' velocities; writes velocities, positions and the cache.
     * {@code h} is the iteration's length and {@code fraction} the integrator's
     * {@link Integrator#constantAccelerationFraction}, used only by {@link ImpulseTiming#THIS_ITERATION},
     * and {@code gravity} the magnitude of the world's gravity, which sets the bounce threshold.
     */
    void solve(ContactConstraint[] cs, int n, double h, int maxBodyId, WarmStartCache cache, ContactSettings settings,
            double fraction, double gravity) {
        boolean thisIteration = settings.timing() == ImpulseTiming.THIS_ITERATION;
        cache.beginLookups();
        for (int k = 0; k < n; k++) {
            prepare(cs[k], cache);
        }
        // 0 for NEXT_ITERATION timing: an impulse moves nothing in the iteration that finds it
        double moveFraction = thisIteration ? fraction : 0.0;
        packed.pack(cs, n, maxBodyId, h, moveFraction);
        packed.warmStart();
        packed.velocityPasses(settings.velocityPasses());
        packed.unpackVelocities(cs);
        if (thisIteration) {
            // before restitution: a bounce starts at the touch, not over the iteration before it
            packed.displaceByVelocityChange(fraction * h);
        }
        double bounceThreshold = Math.max(RESTITUTION_THRESHOLD, RESTING_APPROACH_FACTOR * gravity * h);
        for (int k = 0; k < n; k++) {
            if (solvable(cs[k])) {
                applyRestitution(cs[k], bounceThreshold);
            }
            finish(cs[k]);
        }
        cache.store(cs, n);
        packed.positionPasses(cs, settings.positionPasses(), positionRate, MAX_CORRECTION);
        packed.applyDisplacements();
    }

    static boolean solvable(ContactConstraint c) {
        return !c.sensorOnly && (c.invMassA + c.invMassB + c.invInertiaA + c.invInertiaB) > 0.0;
    }

    private static void prepare(ContactConstraint c, WarmStartCache cache) {
        Body a = c.a;
        Body b = c.b;
        c.invMassA = a.solverInverseMass();
        c.invMassB = b.solverInverseMass();
        c.invInertiaA = a.solverInverseInertia();
        c.invInertiaB = b.solverInverseInertia();
        double tx = c.tx();
        double ty = c.ty();
        for (int i = 0; i < c.pointCount; i++) {
            double rnA = c.rAx[i] * c.ny - c.rAy[i] * c.nx;
            double rnB = c.rBx[i] * c.ny - c.rBy[i] * c.nx;
            double kn = c.invMassA + c.invMassB + c.invInertiaA * rnA * rnA + c.invInertiaB * rnB * rnB;
            c.normalMass[i] = kn > 0.0 ? 1.0 / kn : 0.0;
            double rtA = c.rAx[i] * ty - c.rAy[i] * tx;
            double rtB = c.rBx[i] * ty - c.rBy[i] * tx;
            double kt = c.invMassA + c.invMassB + c.invInertiaA * rtA * rtA + c.invInertiaB * rtB * rtB;
            c.tangentMass[i] = kt > 0.0 ? 1.0 / kt : 0.0;
            c.approachVelocity[i] = relativeVelocityX(c, i) * c.nx + relativeVelocityY(c, i) * c.ny;
            int entry = c.sensorOnly ? -1 : cache.find(c.pairKey, c.featureId[i]);
            if (entry >= 0) {
                c.normalImpulse[i] = cache.normalImpulse(entry);
                c.tangentImpulse[i] = cache.tangentImpulse(entry);
            }
            if (c.vertexPoint[i]) {
                anchor(c, i, entry, cache);
            }
        }
    }

    /**
     * Static friction anchor: the material points of both bodies at the contact, kept while the
     * contact holds without sliding. Their tangential drift is the slip the velocity passes cannot
     * see (gravity moves a resting body a little inside each integration step); position
     * correction takes it back out, so a box on a slope it should stick to stays put.
     */
    private static void anchor(ContactConstraint c, int i, int entry, WarmStartCache cache) {
        Body a = c.a;
        Body b = c.b;
        if (entry >= 0 && cache.anchored(entry)) {
            double pax = a.centerX() + a.cos * cache.anchorAx(entry) - a.sin * cache.anchorAy(entry);
            double pay = a.centerY() + a.sin * cache.anchorAx(entry) + a.cos * cache.anchorAy(entry);
            double pbx = b.centerX() + b.cos * cache.anchorBx(entry) - b.sin * cache.anchorBy(entry);
            double pby = b.centerY() + b.sin * cache.anchorBx(entry) + b.cos * cache.anchorBy(entry);
            double slip = (pbx - pax) * c.tx() + (pby - pay) * c.ty();
            if (Math.abs(slip) <= ANCHOR_RESET) {
                c.anchorAx[i] = cache.anchorAx(entry);
                c.anchorAy[i] = cache.anchorAy(entry);
                c.anchorBx[i] = cache.anchorBx(entry);
                c.anchorBy[i] = cache.anchorBy(entry);
                c.slip[i] = slip;
                c.anchored[i] = true;
                return;
            }
        }
        c.anchorAx[i] = a.cos * c.rAx[i] + a.sin * c.rAy[i];
        c.anchorAy[i] = -a.sin * c.rAx[i] + a.cos * c.rAy[i];
        c.anchorBx[i] = b.cos * c.rBx[i] + b.sin * c.rBy[i];
        c.anchorBy[i] = -b.sin * c.rBx[i] + b.cos * c.rBy[i];
        c.slip[i] = 0.0;
        c.anchored[i] = true;
    }

    /** x of the velocity of B's point minus A's point at contact point i: (vB + ωB×rB) − (vA + ωA×rA). */
    private static double relativeVelocityX(ContactConstraint c, int i) {
        return (c.b.vx - c.b.w * c.rBy[i]) - (c.a.vx - c.a.w * c.rAy[i]);
    }

    private static double relativeVelocityY(ContactConstraint c, int i) {
        return (c.b.vy + c.b.w * c.rBx[i]) - (c.a.vy + c.a.w * c.rAx[i]);
    }

    /** Applies impulse (px, py) at point i: −P to A, +P to B, with the torques r × P. */
    private static void applyImpulse(ContactConstraint c, int i, double px, double py) {
        Body a = c.a;
        Body b = c.b;
        a.vx -= c.invMassA * px;
        a.vy -= c.invMassA * py;
        a.w -= c.invInertiaA * (c.rAx[i] * py - c.rAy[i] * px);
        b.vx += c.invMassB * px;
        b.vy += c.invMassB * py;
        b.w += c.invInertiaB * (c.rBx[i] * py - c.rBy[i] * px);
    }

    /**
     * The speculative allowance: how fast point i may still approach. With NEXT_ITERATION timing
     * (fraction f = 0): a gap s may close at up to s/h over the next iteration's motion, a touching point
     * not at all. When impulses move the bodies this iteration (f > 0), the point was found at s
     * after this iteration's motion, made at the approach velocity v₀ measured before the solve; a
     * velocity v moves it by (v − v₀)·f·h more in this iteration and by v·h in the next. It may
     * approach at up to the smaller of s/(f·h) − v₀ (it ends this iteration no deeper than it is,
     * touching if apart; a resting contact, s = −f·g·h² and v₀ = −g·h, gets 0, so its support
     * cancels the gravity drop exactly) and ((s + slop)/h − f·v₀)/(1 + f) (it ends the next
     * iteration no deeper than the slop, so a fast body cannot cross a thin wall then).
     */
    static double allowance(ContactConstraint c, int i, double h, double moveFraction) {
        if (moveFraction > 0.0) {
            double s = c.separation[i];
            double v0 = c.approachVelocity[i];
            double thisOne = s / (moveFraction * h) - v0;
            double nextOne = ((s + c.slop) / h - moveFraction * v0) / (1.0 + moveFraction);
            double allowed = Math.min(thisOne, nextOne);
            return allowed > 0.0 ? allowed : 0.0;
        }
        return c.separation[i] > 0.0 ? c.separation[i] / h : 0.0;
    }

    /**
     * Bounce: points that were approaching faster than the threshold and actually pushed get the
     * normal velocity −e·(approach velocity). Done after the passes so the resting answer is found
     * first, and only where a push happened, so a speculative point that never closed does not bounce.
     */
    private static void applyRestitution(ContactConstraint c, double threshold) {
        if (c.restitution == 0.0) {
            return;
        }
        for (int i = 0; i < c.pointCount; i++) {
            if (c.approachVelocity[i] > -threshold || c.maxNormalImpulse[i] == 0.0) {
                continue;
            }
            double vn = relativeVelocityX(c, i) * c.nx + relativeVelocityY(c, i) * c.ny;
            double old = c.normalImpulse[i];
            double updated = Math.max(0.0, old - c.normalMass[i] * (vn + c.restitution * c.approachVelocity[i]));
            c.normalImpulse[i] = updated;
            double d = updated - old;
            applyImpulse(c, i, d * c.nx, d * c.ny);
        }
    }

    /** Marks sliding points (friction at its bound) and whether the pair touched this iteration. */
    private static void finish(ContactConstraint c) {
        boolean touching = false;
        for (int i = 0; i < c.pointCount; i++) {
            double limit = c.friction * c.normalImpulse[i];
            c.sliding[i] = !(c.normalImpulse[i] > 0.0) || Math.abs(c.tangentImpulse[i]) >= limit * (1.0 - 1e-9);
            touching |= c.separation[i] <= 0.0 || c.maxNormalImpulse[i] > 0.0;
        }
        c.touching = touching;
    }
}
