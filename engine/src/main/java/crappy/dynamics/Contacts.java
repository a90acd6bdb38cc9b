package crappy.dynamics;

import crappy.collision.AabbSet;
import crappy.collision.BroadPhase;
import crappy.collision.Manifold;
import crappy.collision.NarrowPhase;
import crappy.collision.PairBuffer;
import crappy.collision.Pose;
import crappy.collision.ShapeBounds;
import crappy.collision.SmoothEnds;
import crappy.collision.StaticIndex;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.Vec2;
import java.util.Arrays;
import java.util.List;

/**
 * The collision stages of one world, run once per iteration in this order: {@link #findPairs},
 * {@link #collide}, {@link #solve}, {@link #dispatchCallbacks}. Owns the broad phase (static index
 * plus sort-and-sweep), the narrow phase, the contact list, the solver and its warm-start cache.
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

    private final BroadPhase broadPhase = new BroadPhase();
    private final NarrowPhase narrowPhase = new NarrowPhase();
    private final ContactSolver solver = new ContactSolver();
    private final WarmStartCache cache = new WarmStartCache();
    private final AabbSet movingBounds = new AabbSet();
    private final PairBuffer pairs = new PairBuffer();
    private final Manifold manifold = new Manifold();
    private StaticIndex staticIndex = StaticIndex.EMPTY;
    private Body[] indexedStatics = new Body[0];
    private Body[] byId = new Body[16];
    private Pose[] poseById = new Pose[16];
    private double[] travelById = new double[16];
    /** {@link SmoothEnds} flags of static edges (0 for every other body). */
    private int[] smoothById = new int[16];
    private double[] reachById = new double[16];
    private boolean[] reachKnown = new boolean[16];
    private int[] tagsHitById = new int[16];
    private boolean[] hitById = new boolean[16];
    private int[] touchedIds = new int[16];
    private int maxBodyId = -1;
    private int tagUnion;
    /** The {@link Dynamics#version} the id table, static index and filter unions were built at. */
    private long seenVersion = -1;
    private int maskUnion;
    /** This iteration's contacts: written by {@link #collide}, solved in place, read by the callbacks and sleep. */
    private final ContactSet contacts = new ContactSet();
    /**
     * The asleep bodies' bounds (grown by the base margin): a fixed index like the statics', rebuilt
     * only when bodies fall asleep or wake ({@link Dynamics#listsVersion}).
     */
    private StaticIndex sleeperIndex = StaticIndex.EMPTY;
    private long sleeperIndexVersion = -1;
    private final AabbSet sleeperBounds = new AabbSet();
    /** Bodies woken by the current narrow-phase pass, from which waking spreads. */
    private Body[] woken = new Body[16];
    private int wokenCount;
    private final PairBuffer neighbours = new PairBuffer();
    /** The arguments of the last {@link #findPairs}, to find pairs again once bodies have woken. */
    private Dynamics pairsDynamics;
    private double pairsH;
    private final SleepStage sleepStage = new SleepStage();
    private final AabbSet wakeBounds = new AabbSet();
    private final Pose wakePose = new Pose();

    /**
     * Broad phase. Reads every body's shape and transform and moving bodies' velocities; writes
     * candidate pairs in id order. Rebuilds the static index only when the set of static bodies
     * has changed (static bodies never move).
     */
    public void findPairs(Dynamics dynamics, double h) {
        pairsDynamics = dynamics;
        pairsH = h;
        dynamics.refreshSleepLists();
        List<Body> bodies = dynamics.bodies();
        boolean skip = dynamics.skipsUnusedStages();
        if (!skip || dynamics.version != seenVersion) {
            refreshLookup(bodies);
            refreshStaticIndex(bodies);
            collectFilterUnions(bodies);
            seenVersion = dynamics.version;
        }
        movingBounds.clear();
        for (int i = 0; i < dynamics.movingCount; i++) {
            Body b = dynamics.moving[i];
            if (skip && cannotCollideAtAll(b)) {
                continue;
            }
            int id = b.id();
            Pose pose = poseOf(b);
            double travel = b.type() == BodyType.STATIC ? 0.0
                    : (Math.sqrt(b.vx * b.vx + b.vy * b.vy) + Math.abs(b.w) * reach(b)) * h;
            travelById[id] = travel;
            ShapeBounds.add(movingBounds, id, b.shape(), pose, travel + BASE_MARGIN);
        }
        refreshSleeperIndex(dynamics, skip);
        broadPhase.findPairs(movingBounds, staticIndex, sleeperIndex, pairs);
    }

    /**
     * Rebuilds the sleepers' index when the set of asleep bodies has changed. Asleep bodies do not
     * move (anything that would move one wakes it), so their poses and bounds stay valid meanwhile.
     */
    private void refreshSleeperIndex(Dynamics dynamics, boolean skip) {
        if (dynamics.listsVersion == sleeperIndexVersion) {
            return;
        }
        sleeperIndexVersion = dynamics.listsVersion;
        sleeperBounds.clear();
        for (int i = 0; i < dynamics.sleeperCount; i++) {
            Body b = dynamics.sleepers[i];
            if (skip && cannotCollideAtAll(b)) {
                continue;
            }
            travelById[b.id()] = 0.0;
            ShapeBounds.add(sleeperBounds, b.id(), b.shape(), poseOf(b), BASE_MARGIN);
        }
        sleeperIndex = sleeperBounds.size() == 0 ? StaticIndex.EMPTY : StaticIndex.of(sleeperBounds);
    }

    /** OR of every body's tags, and of every body's can-collide mask (negative: some body accepts anything). */
    private void collectFilterUnions(List<Body> bodies) {
        int tags = 0;
        int masks = 0;
        for (int i = 0, n = bodies.size(); i < n; i++) {
            Body b = bodies.get(i);
            tags |= b.tags();
            masks |= b.canCollideWith();
        }
        tagUnion = tags;
        maskUnion = masks;
    }

    /**
     * True when no body in the world could pass {@link ContactFilter#mayTouch} with {@code b}: its
     * mask admits none of the tags present, or no mask admits its tags. Such a body gets no
     * broad-phase proxy; every pair it would have been in is rejected by the filter anyway, so
     * the contacts are the same.
     */
    private boolean cannotCollideAtAll(Body b) {
        int mask = b.canCollideWith();
        boolean admitsSome = mask < 0 || (mask & tagUnion) != 0;
        boolean admittedBySome = maskUnion < 0 || (maskUnion & b.tags()) != 0;
        return !admitsSome || !admittedBySome;
    }

    private void refreshLookup(List<Body> bodies) {
        int max = bodies.isEmpty() ? -1 : bodies.get(bodies.size() - 1).id();
        if (max >= byId.length) {
            int cap = Math.max(max + 1, 2 * byId.length);
            byId = Arrays.copyOf(byId, cap);
            poseById = Arrays.copyOf(poseById, cap);
            travelById = Arrays.copyOf(travelById, cap);
            smoothById = Arrays.copyOf(smoothById, cap);
            reachById = Arrays.copyOf(reachById, cap);
            reachKnown = Arrays.copyOf(reachKnown, cap);
            tagsHitById = Arrays.copyOf(tagsHitById, cap);
            hitById = Arrays.copyOf(hitById, cap);
        }
        maxBodyId = max;
        for (int i = 0, n = bodies.size(); i < n; i++) {
            Body b = bodies.get(i);
            byId[b.id()] = b;
        }
    }

    private void refreshStaticIndex(List<Body> bodies) {
        int k = 0;
        boolean same = true;
        for (int i = 0, n = bodies.size(); i < n; i++) {
            Body b = bodies.get(i);
            if (b.type() == BodyType.STATIC) {
                same &= k < indexedStatics.length && indexedStatics[k] == b;
                k++;
            }
        }
        if (same && k == indexedStatics.length) {
            return;
        }
        indexedStatics = new Body[k];
        AabbSet set = new AabbSet();
        k = 0;
        for (int i = 0, n = bodies.size(); i < n; i++) {
            Body b = bodies.get(i);
            if (b.type() == BodyType.STATIC) {
                indexedStatics[k++] = b;
                travelById[b.id()] = 0.0;
                ShapeBounds.add(set, b.id(), b.shape(), poseOf(b), 0.0);
            }
        }
        staticIndex = StaticIndex.of(set);
        markSmoothEnds();
    }

    /** Finds the static edges whose ends join a neighbour smoothly (see {@link SmoothEnds}). */
    private void markSmoothEnds() {
        int edges = 0;
        for (Body b : indexedStatics) {
            if (b.shape() instanceof EdgeShape) {
                edges++;
            }
        }
        double[] sx = new double[edges];
        double[] sy = new double[edges];
        double[] ex = new double[edges];
        double[] ey = new double[edges];
        int k = 0;
        for (Body b : indexedStatics) {
            if (b.shape() instanceof EdgeShape e) {
                double c = b.cos;
                double s = b.sin;
                sx[k] = c * e.start().x() - s * e.start().y() + b.originX();
                sy[k] = s * e.start().x() + c * e.start().y() + b.originY();
                ex[k] = c * e.end().x() - s * e.end().y() + b.originX();
                ey[k] = s * e.end().x() + c * e.end().y() + b.originY();
                k++;
            }
        }
        int[] flags = SmoothEnds.of(sx, sy, ex, ey);
        k = 0;
        for (Body b : indexedStatics) {
            if (b.shape() instanceof EdgeShape) {
                smoothById[b.id()] = flags[k++];
            }
        }
    }

    /** The body's current pose, in its reused {@link Pose}. */
    private Pose poseOf(Body b) {
        Pose p = poseById[b.id()];
        if (p == null) {
            p = new Pose();
            poseById[b.id()] = p;
        }
        return p.set(b.originX(), b.originY(), b.cos, b.sin);
    }

    /** Largest distance from the centre of mass to the shape's boundary (cached: shapes are immutable). */
    private double reach(Body b) {
        int id = b.id();
        if (!reachKnown[id]) {
            Vec2 c = b.shape().massProperties(1.0).centroid();
            reachById[id] = reachOf(b.shape(), c.x(), c.y());
            reachKnown[id] = true;
        }
        return reachById[id];
    }

    private static double reachOf(Shape s, double cx, double cy) {
        if (s instanceof CircleShape c) {
            return Math.sqrt(square(c.center().x() - cx) + square(c.center().y() - cy)) + c.radius();
        }
        if (s instanceof PolygonShape p) {
            double r = 0.0;
            for (int i = 0; i < p.vertexCount(); i++) {
                r = Math.max(r, Math.sqrt(square(p.vertexX(i) - cx) + square(p.vertexY(i) - cy)));
            }
            return r;
        }
        Vec2 a = s instanceof EdgeShape e ? e.start() : ((LineShape) s).start();
        Vec2 z = s instanceof EdgeShape e ? e.end() : ((LineShape) s).end();
        return Math.max(Math.sqrt(square(a.x() - cx) + square(a.y() - cy)),
                Math.sqrt(square(z.x() - cx) + square(z.y() - cy)));
    }

    private static double square(double v) {
        return v * v;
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
            findPairs(pairsDynamics, pairsH);
        }
    }

    /** One narrow-phase pass over every pair; true when it woke a body (its contacts are then incomplete). */
    private boolean collideOnce() {
        contacts.clear();
        wokenCount = 0;
        for (int k = 0, n = pairs.size(); k < n; k++) {
            Body a = byId[pairs.lowId(k)];
            Body b = byId[pairs.highId(k)];
            if (!ContactFilter.mayTouch(a, b)) {
                continue;
            }
            boolean sleeperInPair = a.asleep || b.asleep;
            if (sleeperInPair && rests(a) && rests(b)) {
                continue;
            }
            if (collidePair(a, b)) {
                if (sleeperInPair) {
                    wakeSleeperOf(a, b);
                }
                contacts.add(a, b, manifold);
            }
        }
        return wokenCount > 0;
    }

    /** Runs the narrow phase on (a, b), a the lower id, into {@link #manifold}; true when it reported a point. */
    private boolean collidePair(Body a, Body b) {
        double margin = travelById[a.id()] + travelById[b.id()] + BASE_MARGIN;
        narrowPhase.collide(a.shape(), poseById[a.id()], smoothById[a.id()], b.shape(), poseById[b.id()],
                smoothById[b.id()], margin, manifold);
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
            ShapeBounds.add(wakeBounds, w.id(), w.shape(), poseById[w.id()], BASE_MARGIN);
            sleeperIndex.query(w.id(), wakeBounds.minX(0), wakeBounds.minY(0), wakeBounds.maxX(0), wakeBounds.maxY(0),
                    neighbours);
            for (int k = 0, n = neighbours.size(); k < n; k++) {
                Body a = byId[neighbours.lowId(k)];
                Body b = byId[neighbours.highId(k)];
                if ((a.asleep || b.asleep) && ContactFilter.mayTouch(a, b) && collidePair(a, b)) {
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
        solver.solve(contacts, h, maxBodyId, cache, settings, fraction, gravity);
    }

    /**
     * Callbacks, after the impulses: {@code collidedWith} on both bodies of every touching pair in
     * pair (id) order, then {@code collidedWithTags} once per body that touched anything, in id
     * order, with the OR of the tags of everything it touched. Reads contacts; writes nothing.
     */
    public void dispatchCallbacks() {
        int touched = 0;
        for (int k = 0; k < contacts.count; k++) {
            if (!contacts.touching[k]) {
                continue;
            }
            Body a = contacts.bodyA[k];
            Body b = contacts.bodyB[k];
            a.callbacks().collidedWith(b.view());
            b.callbacks().collidedWith(a.view());
            touched = markHit(a, b.tags(), touched);
            touched = markHit(b, a.tags(), touched);
        }
        Arrays.sort(touchedIds, 0, touched);
        for (int k = 0; k < touched; k++) {
            int id = touchedIds[k];
            int bits = tagsHitById[id];
            tagsHitById[id] = 0;
            hitById[id] = false;
            byId[id].callbacks().collidedWithTags(bits);
        }
    }

    /** Records that {@code body} touched something tagged {@code tags}; returns the new touched count. */
    private int markHit(Body body, int tags, int touched) {
        int id = body.id();
        tagsHitById[id] |= tags;
        if (hitById[id]) {
            return touched;
        }
        hitById[id] = true;
        if (touched == touchedIds.length) {
            touchedIds = Arrays.copyOf(touchedIds, touched * 2);
        }
        touchedIds[touched] = id;
        return touched + 1;
    }

    /** The warm-start cache, for the world's full state. */
    public WarmStartState capture() {
        return cache.capture();
    }

    /** Puts back a captured cache; the next iteration warm-starts from it exactly as the original run did. */
    public void restore(WarmStartState state) {
        cache.restore(state);
        contacts.clear();
    }
}
