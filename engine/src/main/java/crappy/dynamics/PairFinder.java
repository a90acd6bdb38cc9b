package crappy.dynamics;

import crappy.collision.AabbSet;
import crappy.collision.BroadPhase;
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
 * The broad-phase stage: finds the candidate pairs of an iteration, in id order, from the static
 * bodies' index (built once, rebuilt only when the set of static bodies changes), the asleep
 * bodies' index (rebuilt when bodies fall asleep or wake) and a sort-and-sweep over the moving
 * bodies' bounds, each grown by how far the body can travel in the iteration (see
 * {@link Contacts}). Keeps, per body id, what the narrow phase needs next: the body, its pose, its
 * travel and its smooth-end flags.
 */
final class PairFinder {
    private final BroadPhase broadPhase = new BroadPhase();
    private final AabbSet movingBounds = new AabbSet();
    private final PairBuffer pairs = new PairBuffer();
    private StaticIndex staticIndex = StaticIndex.EMPTY;
    private Body[] indexedStatics = new Body[0];
    private Body[] byId = new Body[16];
    private Pose[] poseById = new Pose[16];
    private double[] travelById = new double[16];
    /** {@link SmoothEnds} flags of static edges (0 for every other body). */
    private int[] smoothById = new int[16];
    private double[] reachById = new double[16];
    private boolean[] reachKnown = new boolean[16];
    private int maxBodyId = -1;
    private int tagUnion;
    /** The {@link Dynamics#version} the id table, static index and filter unions were built at. */
    private long seenVersion = -1;
    private int maskUnion;
    /**
     * The asleep bodies' bounds (grown by the base margin): a fixed index like the statics', rebuilt
     * only when bodies fall asleep or wake ({@link Dynamics#listsVersion}).
     */
    private final StaticIndex sleeperIndex = StaticIndex.empty();
    private long sleeperIndexVersion = -1;
    private final AabbSet sleeperBounds = new AabbSet();
    /** The arguments of the last {@link #findPairs}, to find pairs again once bodies have woken. */
    private Dynamics pairsDynamics;
    private double pairsH;

    /** The candidate pairs of the last {@link #findPairs}, in id order. */
    PairBuffer pairs() {
        return pairs;
    }

    /** Finds the pairs again with the last arguments (bodies have woken since). */
    void findAgain() {
        findPairs(pairsDynamics, pairsH);
    }

    /** The body with {@code id} (in the world when the pairs were found). */
    Body body(int id) {
        return byId[id];
    }

    /** The pose of body {@code id} when the pairs were found. */
    Pose pose(int id) {
        return poseById[id];
    }

    /** How far body {@code id} can travel in the iteration (0 for static and asleep bodies). */
    double travel(int id) {
        return travelById[id];
    }

    /** The {@link SmoothEnds} flags of body {@code id}. */
    int smooth(int id) {
        return smoothById[id];
    }

    /** The asleep bodies' index. */
    StaticIndex sleeperIndex() {
        return sleeperIndex;
    }

    /** The largest body id in the world (-1 when it is empty). */
    int maxBodyId() {
        return maxBodyId;
    }

    /**
     * Broad phase. Reads every body's shape and transform and moving bodies' velocities; writes
     * candidate pairs in id order. Rebuilds the static index only when the set of static bodies
     * has changed (static bodies never move).
     */
    void findPairs(Dynamics dynamics, double h) {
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
            ShapeBounds.add(movingBounds, id, b.shape(), pose, travel + Contacts.BASE_MARGIN);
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
            ShapeBounds.add(sleeperBounds, b.id(), b.shape(), poseOf(b), Contacts.BASE_MARGIN);
        }
        sleeperIndex.rebuild(sleeperBounds);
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
        }
        maxBodyId = max;
        // room for every body in the sleepers' index, so falling asleep never allocates
        sleeperBounds.reserve(bodies.size());
        sleeperIndex.reserve(bodies.size());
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
}
