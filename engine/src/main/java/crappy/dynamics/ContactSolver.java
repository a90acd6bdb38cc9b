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
 * <p>Stages, each on the one {@link ContactSet} the narrow phase wrote: prepare
 * ({@link ContactPreparation}: masses, arms, approach velocity, warm-start lookup, friction
 * anchors, allowances; the solvable contacts' bodies get {@link SolverBodies} slots) → impacts
 * ({@link ImpactPasses}: restitution as sequential pairwise impacts, a two-point contact's pair at
 * once) → warm start → velocity passes ({@link VelocityPasses}: friction point by point, then
 * normal with speculative allowance, a two-point contact's pair at once) → store velocities → with
 * {@link ImpulseTiming#THIS_ITERATION} the displacement by the passes' velocity change → store
 * impulses in the warm-start cache → position correction ({@link PositionPasses}) → apply
 * displacements. Penetration is removed by moving bodies (non-linear Gauss–Seidel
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

    private final SolverBodies bodies = new SolverBodies();
    private final ImpactPasses impacts = new ImpactPasses();
    private final SoftStepPasses softPasses = new SoftStepPasses();
    private final SoftConstraints softConstraints = new SoftConstraints();
    private final SoftSchedule softSchedule = new SoftSchedule();
    /** Indexes of the contacts the solver pushes on (not sensors, some body movable), in contact order. */
    private int[] solvable = new int[16];
    private int solvableCount;

    /**
     * Solves one iteration's contacts in place. Reads their geometry and the bodies' velocities;
     * writes the contacts' impulses, sliding and touching flags, velocities, positions and the cache.
     * {@code h} is the iteration's length and {@code fraction} the integrator's
     * {@link Integrator#constantAccelerationFraction}, used only by {@link ImpulseTiming#THIS_ITERATION},
     * and {@code gravity} the magnitude of the world's gravity, which sets the bounce threshold.
     */
    void solve(ContactSet set, double h, int maxBodyId, WarmStartCache cache, ContactSettings settings,
            double fraction, double gravity) {
        boolean thisIteration = settings.timing() == ImpulseTiming.THIS_ITERATION;
        // 0 for NEXT_ITERATION: an impulse moves nothing in the iteration that finds it
        double moveFraction = thisIteration ? fraction : 0.0;
        prepare(set, cache, maxBodyId, h, moveFraction, true);
        boolean bounced = impacts.solve(set, solvable, solvableCount, bodies,
                Math.max(RESTITUTION_THRESHOLD, RESTING_APPROACH_FACTOR * gravity * h));
        if (bounced && thisIteration) {
            // a bounce changes velocities only: what the passes change is measured from after it
            bodies.restartVelocityChange();
        }
        VelocityPasses.warmStart(set, solvable, solvableCount, bodies);
        VelocityPasses.solve(set, solvable, solvableCount, bodies, settings.velocityPasses());
        bodies.storeVelocities();
        if (thisIteration) {
            bodies.displaceByVelocityChange(fraction * h);
        }
        finishAll(set);
        cache.store(set);
        PositionPasses.correct(set, solvable, solvableCount, bodies, settings.positionPasses(), POSITION_RATE,
                MAX_CORRECTION);
        bodies.applyDisplacements();
    }

    /**
     * The soft step ({@link SoftStep}): one iteration's contacts, found at its start, solved inside
     * its {@code substeps} sub-steps of {@code h}, which also integrate every moving body of
     * {@code dynamics}. Per sub-step: velocities integrated (forces at the current state), the
     * slots take them, warm start, the biased passes, velocities stored, positions integrated, the
     * slots' shifts and turns measured, the relax pass, velocities stored; all on the solvable
     * contacts prepared once, straight into {@link SoftConstraints}. Then restitution, the bodies'
     * cos and sin brought up to date, and one sweep that writes the impulses back to the
     * contacts, sets their sliding and touching flags and makes the warm-start store. Reads the contacts, the cache and the bodies; writes velocities, poses, the
     * contacts' impulses and flags and the cache.
     */
    void solveSoft(ContactSet set, Dynamics dynamics, double h, int substeps, int maxBodyId, WarmStartCache cache,
            ContactSettings settings, double gx, double gy) {
        double iteration = h * substeps;
        SoftStep soft = settings.softStep();
        ContactSprings springs = softPasses.prepare(soft, h);
        SoftConstraints constraints = softConstraints;
        prepareSoft(set, cache, maxBodyId, springs);
        for (int step = 0; step < substeps; step++) {
            dynamics.integrateVelocities(h, gx, gy);
            bodies.loadVelocities();
            SoftStepPasses.warmStart(constraints, bodies);
            // the relax pass estimates the separations at the poses the next biased passes start
            // from; the first sub-step's poses are those the contacts were found at
            boolean moved = step > 0 && !soft.relax();
            softPasses.solve(constraints, bodies, settings.velocityPasses(), moved);
            bodies.storeVelocities();
            dynamics.integratePositions(h);
            bodies.measureDisplacements();
            if (soft.relax()) {
                softPasses.relax(constraints, bodies);
                bodies.storeVelocities();
            }
        }
        double gravity = Math.sqrt(gx * gx + gy * gy);
        SoftStepPasses.restitution(constraints, bodies,
                Math.max(RESTITUTION_THRESHOLD, RESTING_APPROACH_FACTOR * gravity * iteration));
        bodies.storeVelocities();
        dynamics.refreshTrig();
        SoftFinish.finish(set, constraints, cache);
        bodies.applyDisplacements();
    }

    /**
     * Prepare: every contact's masses, lever arms and effective masses, approach velocities,
     * warm-started impulses and friction anchors; then, for each solvable contact in order, its
     * bodies' solver slots and, with {@code speculative}, its speculative allowances and its
     * two-point block.
     */
    private void prepare(ContactSet set, WarmStartCache cache, int maxBodyId, double h, double moveFraction,
            boolean speculative) {
        begin(set, cache, maxBodyId);
        for (int k = 0; k < set.count; k++) {
            ContactPreparation.prepare(set, k, cache);
            if (solvable(set, k)) {
                if (speculative) {
                    ContactPreparation.prepareSolvable(set, k, h, moveFraction);
                }
                takeSlots(set, k);
            }
        }
    }

    /** Starts a prepare of {@code set}'s contacts: lookups from the cache's start, no slots, nothing solvable yet. */
    private void begin(ContactSet set, WarmStartCache cache, int maxBodyId) {
        cache.beginLookups();
        bodies.begin(maxBodyId);
        solvableCount = 0;
        if (solvable.length < set.count) {
            solvable = new int[Math.max(set.count, 2 * solvable.length)];
        }
    }

    /** Solvable contact {@code k} joins the solvable list and its bodies get their slots. */
    private void takeSlots(ContactSet set, int k) {
        solvable[solvableCount++] = k;
        set.slotA[k] = bodies.slotOf(set.bodyA[k]);
        set.slotB[k] = bodies.slotOf(set.bodyB[k]);
    }

    /**
     * The soft step's prepare, in three sweeps: every contact's solver masses, and the solvable
     * ones' slots, in contact order; the schedule and the constraints' layout; then, in contact
     * order (the warm-start cache's), each solvable contact prepared straight into its constraint
     * ({@link SoftPreparation}) and every other one in the {@link ContactSet} as before.
     */
    private void prepareSoft(ContactSet set, WarmStartCache cache, int maxBodyId, ContactSprings springs) {
        begin(set, cache, maxBodyId);
        for (int k = 0; k < set.count; k++) {
            ContactPreparation.prepareMasses(set, k);
            if (solvable(set, k)) {
                takeSlots(set, k);
            }
        }
        SoftConstraints constraints = softConstraints;
        softSchedule.build(set, solvable, solvableCount, bodies.slotCount());
        constraints.layout(set, softSchedule.order, softSchedule.pairedWithNext, solvableCount, springs);
        for (int k = 0; k < set.count; k++) {
            int j = constraints.constraintOf(k);
            if (j >= 0) {
                SoftPreparation.prepare(set, k, constraints, j, cache, bodies);
            } else {
                ContactPreparation.prepare(set, k, cache);
            }
        }
    }

    private static boolean solvable(ContactSet set, int k) {
        double[] d = set.data;
        int base = k * ContactSet.STRIDE;
        return !set.sensorOnly[k] && (d[base + ContactSet.INV_MASS_A] + d[base + ContactSet.INV_MASS_B]
                + d[base + ContactSet.INV_INERTIA_A] + d[base + ContactSet.INV_INERTIA_B]) > 0.0;
    }

    /** Each contact's sliding and touching flags. */
    private static void finishAll(ContactSet set) {
        for (int k = 0; k < set.count; k++) {
            finish(set, k);
        }
    }

    /** Marks sliding points (friction at its bound) and whether the pair touched this iteration. */
    static void finish(ContactSet set, int k) {
        double[] d = set.data;
        double friction = d[k * ContactSet.STRIDE + ContactSet.FRICTION];
        boolean touching = false;
        for (int i = 0; i < set.pointCount[k]; i++) {
            int p = ContactSet.point(k, i);
            set.sliding[k * ContactSet.MAX_POINTS + i] = slides(d[p + ContactSet.NORMAL_IMPULSE],
                    d[p + ContactSet.TANGENT_IMPULSE], friction);
            touching |= d[p + ContactSet.SEPARATION] <= 0.0 || d[p + ContactSet.MAX_NORMAL_IMPULSE] > 0.0;
        }
        set.touching[k] = touching;
    }

    /** A point slides when it has no normal impulse or its friction is at the bound μ·normal. */
    static boolean slides(double normal, double tangent, double friction) {
        double limit = friction * normal;
        return !(normal > 0.0) || Math.abs(tangent) >= limit * (1.0 - 1e-9);
    }
}
