package crappy.dynamics;

import crappy.collision.AabbSet;
import crappy.collision.CirclePair;
import crappy.collision.Manifold;
import crappy.collision.NarrowPhase;
import crappy.collision.PairBuffer;
import crappy.collision.Pose;
import crappy.collision.ShapeBounds;
import java.util.Arrays;
import java.util.List;

/**
 * The collision stages of one world, run once per iteration in this order: {@link #findPairs}
 * (the broad phase, {@link PairFinder}), {@link #collide} (the narrow phase, here, with the waking
 * it causes), {@link #solve} ({@link ContactSolver}, with its warm-start cache) and
 * {@link #dispatchCallbacks} ({@link CallbackDispatch}); at the end of an update
 * {@link #updateSleep} ({@link SleepStage}). The narrow phase writes the iteration's contacts into
 * one {@link ContactSet}, which every later stage reads or updates in place.
 *
 * <p>Anti-tunnelling: every moving body's bounds are grown by how far it can travel in one
 * iteration (|v|·h plus |ω|·h times its reach from the centre of mass) plus a small base margin,
 * and the narrow phase reports points up to that distance apart. The solver lets such a
 * speculative point close at most its gap per iteration, so a body that would cross a wall within
 * the next iteration is stopped at its surface. At the default configuration a radius-0.1 circle
 * at 500 m/s moves 0.1 per iteration and is caught the iteration before it reaches the wall.
 *
 * <p>Deterministic because pairs come out of the broad phase in id order, contacts are built and
 * solved in that order, and callbacks fire in it.
 */
public final class Contacts {
    /** Speculative distance every pair gets (m) on top of how far its bodies can move in an iteration. */
    static final double BASE_MARGIN = 4 * ContactSolver.LINEAR_SLOP;

    private final PairFinder pairFinder = new PairFinder();
    private final NarrowPhase narrowPhase = new NarrowPhase();
    private final ContactSolver solver = new ContactSolver();
    private final WarmStartCache cache = new WarmStartCache();
    private final CallbackDispatch callbacks = new CallbackDispatch();
    private final SleepStage sleepStage = new SleepStage();
    private final Manifold manifold = new Manifold();
    private final CirclePair circlePair = new CirclePair();
    /** Whether the last {@link #collidePair} was of two circles, its contact in {@link #circlePair}. */
    private boolean circlePairMade;
    /** This iteration's contacts: written by {@link #collide}, solved in place, read by the callbacks and sleep. */
    private final ContactSet contacts = new ContactSet();
    /** Bodies woken by the current narrow-phase pass, from which waking spreads. */
    private Body[] woken = new Body[16];
    private int wokenCount;
    private final PairBuffer neighbours = new PairBuffer();
    private final AabbSet wakeBounds = new AabbSet();
    private final Pose wakePose = new Pose();
    /**
     * Whether a body of some contact in {@link #contacts} had callbacks when the contact was made:
     * without one the callback stage has nobody to tell and skips its pass over the contacts. No
     * user code runs between the narrow phase and the callbacks, so none can be set meanwhile.
     */
    private boolean contactsHaveCallbacks;

    /**
     * Broad phase ({@link PairFinder}). Reads every body's shape and transform and moving bodies'
     * velocities; writes candidate pairs in id order.
     */
    public void findPairs(Dynamics dynamics, double h) {
        pairFinder.findPairs(dynamics, h);
    }

    /**
     * Narrow phase. Reads candidate pairs, the contact filter (tags, masks, cannot-collide sets) and
     * transforms; writes one contact per touching or nearly touching pair, in pair order.
     *
     * <p>Sleeping: asleep bodies pair only with moving ones (the broad phase keeps them in their
     * own index), and a pair of an asleep body with a kinematic one at rest is skipped, since
     * neither can push the other. A contact between an asleep body and an active one wakes the
     * asleep one; waking then spreads from it to every asleep body it touches, and so on through
     * the island, and the pairs are found and the pass made again, so that the contacts are those
     * of the woken bodies, still in pair order. Without sleepers this is one plain pass.
     */
    public void collide() {
        while (collideOnce()) {
            spreadWaking();
            pairFinder.findAgain();
        }
    }

    /** One narrow-phase pass over every pair; true when it woke a body (its contacts are then incomplete). */
    private boolean collideOnce() {
        contacts.clear();
        contactsHaveCallbacks = false;
        wokenCount = 0;
        PairBuffer pairs = pairFinder.pairs();
        PairBodies t = pairFinder.pairBodies();
        // at most one contact per candidate pair
        contacts.reserve(pairs.size());
        for (int k = 0, n = pairs.size(); k < n; k++) {
            int ia = pairs.lowId(k);
            int ib = pairs.highId(k);
            Body a = pairFinder.body(ia);
            Body b = pairFinder.body(ib);
            if (!t.mayTouch(ia, ib, a, b)) {
                continue;
            }
            boolean sleeperInPair = t.asleep(ia) || t.asleep(ib);
            if (sleeperInPair && rests(a) && rests(b)) {
                continue;
            }
            if (collidePair(ia, ib)) {
                if (sleeperInPair) {
                    wakeSleeperOf(a, b);
                }
                if (circlePairMade) {
                    contacts.addCircles(a, b, ia, ib, t, circlePair);
                } else {
                    contacts.add(a, b, ia, ib, t, manifold);
                }
                contactsHaveCallbacks |= t.hasCallbacks(ia) | t.hasCallbacks(ib);
            }
        }
        return wokenCount > 0;
    }

    /**
     * Runs the narrow phase on the bodies at indexes (ia, ib), ia the lower, into {@link #circlePair} for two circles (the
     * pair a pile of circles is made of, from the broad phase's flat centres, and written straight
     * into the contacts) or {@link #manifold} for any other pair; true when it reported a point.
     */
    private boolean collidePair(int ia, int ib) {
        PairFinder f = pairFinder;
        double margin = f.travel(ia) + f.travel(ib) + BASE_MARGIN;
        CircleTable c = f.circles();
        if (c.circle(ia) && c.circle(ib)) {
            circlePairMade = true;
            return circlePair.collide(c.centreX(ia), c.centreY(ia), c.radius(ia), c.centreX(ib), c.centreY(ib),
                    c.radius(ib), margin);
        }
        circlePairMade = false;
        narrowPhase.collide(f.shape(ia), f.pose(ia), f.smooth(ia), f.shape(ib), f.pose(ib), f.smooth(ib), margin,
                manifold);
        return manifold.pointCount() > 0;
    }

    /** Static, asleep, or kinematic without velocity: a body that cannot disturb a sleeper. */
    private static boolean rests(Body b) {
        return b.type() == BodyType.STATIC || b.asleep
                || (b.type() == BodyType.KINEMATIC && b.vx == 0.0 && b.vy == 0.0 && b.w == 0.0);
    }

    /** Wakes whichever of a and b is asleep and remembers it, so waking spreads from it. */
    private void wakeSleeperOf(Body a, Body b) {
        Body sleeper = a.asleep ? a : b;
        if (!sleeper.asleep) {
            return;
        }
        sleeper.wake();
        pairFinder.pairBodies().markAwake(sleeper.index);
        if (wokenCount == woken.length) {
            woken = Arrays.copyOf(woken, 2 * wokenCount);
        }
        woken[wokenCount++] = sleeper;
    }

    /**
     * Breadth first from the bodies this pass woke: every asleep body whose bounds meet a woken
     * one's (in the sleepers' index, still as it was before anything woke) and that the narrow
     * phase finds touching it wakes too. Woken bodies are not moving yet, so their bounds are
     * those of the index.
     */
    private void spreadWaking() {
        for (int q = 0; q < wokenCount; q++) {
            Body w = woken[q];
            neighbours.clear();
            wakeBounds.clear();
            ShapeBounds.add(wakeBounds, w.index, w.shape(), pairFinder.pose(w.index), BASE_MARGIN);
            pairFinder.sleeperIndex().query(w.index, wakeBounds.minX(0), wakeBounds.minY(0), wakeBounds.maxX(0), wakeBounds.maxY(0),
                    neighbours);
            for (int k = 0, n = neighbours.size(); k < n; k++) {
                int ia = neighbours.lowId(k);
                int ib = neighbours.highId(k);
                Body a = pairFinder.body(ia);
                Body b = pairFinder.body(ib);
                if ((a.asleep || b.asleep) && ContactFilter.mayTouch(a, b) && collidePair(ia, ib)) {
                    wakeSleeperOf(a, b);
                }
            }
        }
    }

    /**
     * Wakes every asleep body whose bounds (grown by the base margin) meet those of {@code body}:
     * called before {@code body} leaves the world, so nothing it was holding up stays hanging.
     * Waking spreads from them through contact in the next narrow phase.
     */
    public void wakeSleepersNear(Dynamics dynamics, Body body) {
        if (!dynamics.anyAsleep()) {
            return;
        }
        wakeBounds.clear();
        addBounds(body);
        for (int i = 0, n = dynamics.sleeperCount; i < n; i++) {
            Body s = dynamics.sleepers[i];
            addBounds(s);
            if (wakeBounds.overlaps(0, wakeBounds.size() - 1)) {
                s.wake();
            }
        }
    }

    private void addBounds(Body b) {
        wakePose.set(b.originX(), b.originY(), b.cos, b.sin);
        ShapeBounds.add(wakeBounds, b.id(), b.shape(), wakePose, BASE_MARGIN);
    }

    /**
     * End of an update: the sleep stage ({@link SleepStage}) over the last iteration's contacts.
     * Does nothing while {@code settings} keep sleeping off.
     */
    public void updateSleep(Dynamics dynamics, SleepSettings settings, double deltaT) {
        if (settings.enabled()) {
            sleepStage.update(dynamics, contacts, settings, deltaT);
        }
    }

    /**
     * Contact response for an iteration of length {@code h} with {@code settings}; {@code fraction}
     * is the integrator's {@link Integrator#constantAccelerationFraction} and {@code gravity} the
     * magnitude of the world's gravity (it sets how slow an approach counts as resting). Reads contacts and bodies'
     * velocities; writes velocities, positions (correction) and the warm-start cache.
     */
    public void solve(double h, ContactSettings settings, double fraction, double gravity) {
        solver.solve(contacts, h, pairFinder.maxBodyIndex(), cache, settings, fraction, gravity);
    }

    /**
     * The soft step's contact response, which also integrates: {@code substeps} sub-steps of
     * {@code h} ({@link ContactSolver#solveSoft}). Reads contacts, the cache, gravity (gx, gy) and
     * every moving body of {@code dynamics}; writes their velocities and poses, connectors'
     * length and tension, and the cache.
     */
    public void solveSoft(Dynamics dynamics, double h, int substeps, ContactSettings settings, double gx, double gy) {
        solver.solveSoft(contacts, dynamics, h, substeps, pairFinder.maxBodyIndex(), cache, settings, gx, gy);
    }

    /**
     * What the iterations of an update in which nothing moves leave behind, without running them:
     * with no moving proxy the broad phase finds no pair, so the contacts are empty and the solve
     * stores an empty warm-start cache. Writes the contacts and the cache.
     */
    public void rest() {
        contacts.clear();
        contactsHaveCallbacks = false;
        cache.store(contacts);
    }

    /**
     * Callbacks, after the impulses ({@link CallbackDispatch}): {@code collidedWith} on both bodies
     * of every touching pair in pair (id) order, then {@code collidedWithTags} once per body that
     * touched anything, in id order. Reads contacts; writes nothing.
     */
    public void dispatchCallbacks() {
        if (contactsHaveCallbacks) {
            callbacks.dispatch(contacts, pairFinder.maxBodyIndex());
        }
    }

    /**
     * The contact points of the last iteration, in pair (id) order, with the impulses the solver
     * left on them: a copy, empty before the first update and right after a restore.
     */
    public List<ContactPoint> points() {
        return ContactReadout.points(contacts);
    }

    /** The same points into the reused {@code into}, which allocates nothing once it has grown. */
    public void readPoints(ContactPoints into) {
        ContactReadout.read(contacts, into);
    }

    /**
     * How many bodies the contact stages' per-body storage (broad phase, callbacks, sleep) has room
     * for: it grows with the bodies in the world at once, not with the ids given out, so that bodies
     * coming and going for hours (crash debris) leave it flat.
     */
    public int perBodyCapacity() {
        return Math.max(pairFinder.capacity(), Math.max(callbacks.capacity(), sleepStage.capacity()));
    }

    /** The warm-start cache, for the world's full state. */
    public WarmStartState capture() {
        return cache.capture();
    }

    /** Puts back a captured cache; the next iteration warm-starts from it exactly as the original run did. */
    public void restore(WarmStartState state) {
        cache.restore(state);
        contacts.clear();
        contactsHaveCallbacks = false;
    }
}
