package crappy.dynamics;

import crappy.collision.AabbSet;
import crappy.collision.EnlargedPairs;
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
 * bodies' index (rebuilt when bodies fall asleep or wake) and the moving bodies' bounds, each
 * grown by how far the body can travel in the iteration (see {@link Contacts}), through
 * {@link EnlargedPairs}, which keeps the pairs of enlarged bounds across iterations and sweeps
 * again only when a body has left its enlarged bounds. Keeps, per body, what the narrow phase
 * needs next: the body, its pose, its travel and its smooth-end flags.
 *
 * <p>Proxies, pairs and that per-body state are keyed by the bodies' {@link Body#index() index}
 * (their place in the id-ordered body list), not their id, so that what is kept is bounded by the
 * bodies in the world however many have come and gone. Index order is id order, so the pairs come
 * out in the same order either way. A body's index changes only when the body list changes, and
 * then the lookup is rebuilt and every slot whose body changed is cleared of the last one's state.
 */
final class PairFinder {
    private final EnlargedPairs broadPhase = new EnlargedPairs();
    private final AabbSet movingBounds = new AabbSet();
    private final PairBuffer pairs = new PairBuffer();
    private StaticIndex staticIndex = StaticIndex.EMPTY;
    private Body[] indexedStatics = new Body[0];
    private Body[] byIndex = new Body[16];
    private Pose[] poseByIndex = new Pose[16];
    private double[] travelByIndex = new double[16];
    /** {@link SmoothEnds} flags of static edges (0 for every other body). */
    private int[] smoothByIndex = new int[16];
    private double[] reachByIndex = new double[16];
    private boolean[] reachKnown = new boolean[16];
    /** Circles' radii and world centres, for the narrow phase's circle pairs. */
    private final CircleTable circles = new CircleTable();
    /** The pair loop's per-body values (filter, material, centre, asleep). */
    private final PairBodies pairBodies = new PairBodies();
    private Shape[] shapeByIndex = new Shape[16];
    /** The index of each static body in {@link #indexedStatics} when the static index was built. */
    private int[] indexedStaticIndexes = new int[0];
    private int maxBodyIndex = -1;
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

    /** The body at {@code index} (in the world when the pairs were found). */
    Body body(int index) {
        return byIndex[index];
    }

    /** The shape of the body at {@code index}. */
    Shape shape(int index) {
        return shapeByIndex[index];
    }

    /** The pair loop's per-body values, by index, as of the last {@link #findPairs}. */
    PairBodies pairBodies() {
        return pairBodies;
    }

    /** The pose of the body at {@code index} when the pairs were found. */
    Pose pose(int index) {
        return poseByIndex[index];
    }

    /** How far the body at {@code index} can travel in the iteration (0 for static and asleep bodies). */
    double travel(int index) {
        return travelByIndex[index];
    }

    /** The {@link SmoothEnds} flags of the body at {@code index}. */
    int smooth(int index) {
        return smoothByIndex[index];
    }

    /** The circles among the bodies, with their world centres at {@link #pose}. */
    CircleTable circles() {
        return circles;
    }

    /** The asleep bodies' index. */
    StaticIndex sleeperIndex() {
        return sleeperIndex;
    }

    /** The largest body index in the world, the body count − 1 (-1 when it is empty). */
    int maxBodyIndex() {
        return maxBodyIndex;
    }

    /**
     * How many bodies the per-body arrays have room for: at least the bodies in the world, at most
     * 16 or twice the most bodies there have been in it at once.
     */
    int capacity() {
        return byIndex.length;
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
            int index = b.index;
            Pose pose = poseOf(b);
            pairBodies.place(index, b);
            double travel = b.type() == BodyType.STATIC ? 0.0
                    : (Math.sqrt(b.vx * b.vx + b.vy * b.vy) + Math.abs(b.w) * reach(b)) * h;
            travelByIndex[index] = travel;
            if (circles.circle(index)) {
                ShapeBounds.addCircle(movingBounds, index, circles.centreX(index), circles.centreY(index),
                        circles.radius(index), travel + Contacts.BASE_MARGIN);
            } else {
                ShapeBounds.add(movingBounds, index, b.shape(), pose, travel + Contacts.BASE_MARGIN);
            }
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
            travelByIndex[b.index] = 0.0;
            pairBodies.place(b.index, b);
            ShapeBounds.add(sleeperBounds, b.index, b.shape(), poseOf(b), Contacts.BASE_MARGIN);
        }
        sleeperIndex.rebuild(sleeperBounds);
    }

    /**
     * OR of every body's tags, and of every body's can-collide mask (negative: some body accepts
     * anything); and every body's filter and material in {@link #pairBodies}, which change only
     * with the version too.
     */
    private void collectFilterUnions(List<Body> bodies) {
        int tags = 0;
        int masks = 0;
        for (int i = 0, n = bodies.size(); i < n; i++) {
            Body b = bodies.get(i);
            pairBodies.describe(i, b);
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

    /**
     * Puts every body at its index. A slot whose body changed forgets the last one's cached reach
     * and smooth-end flags (a static edge that moved to another slot has them set again with the
     * static index, which its move rebuilds); slots past the last body drop their bodies, so that
     * bodies that left are not held.
     */
    private void refreshLookup(List<Body> bodies) {
        int n = bodies.size();
        if (n > byIndex.length) {
            int cap = Math.max(n, 2 * byIndex.length);
            byIndex = Arrays.copyOf(byIndex, cap);
            poseByIndex = Arrays.copyOf(poseByIndex, cap);
            travelByIndex = Arrays.copyOf(travelByIndex, cap);
            smoothByIndex = Arrays.copyOf(smoothByIndex, cap);
            reachByIndex = Arrays.copyOf(reachByIndex, cap);
            reachKnown = Arrays.copyOf(reachKnown, cap);
            shapeByIndex = Arrays.copyOf(shapeByIndex, cap);
            circles.grow(cap);
            pairBodies.grow(cap);
        }
        // room for every body in the sleepers' index, so falling asleep never allocates
        sleeperBounds.reserve(n);
        sleeperIndex.reserve(n);
        for (int i = 0; i < n; i++) {
            Body b = bodies.get(i);
            if (byIndex[i] != b) {
                byIndex[i] = b;
                shapeByIndex[i] = b.shape();
                reachKnown[i] = false;
                smoothByIndex[i] = 0;
                travelByIndex[i] = 0.0;
                reserveFor(i, b);
            }
        }
        Arrays.fill(byIndex, n, Math.max(n, maxBodyIndex + 1), null);
        Arrays.fill(shapeByIndex, n, Math.max(n, maxBodyIndex + 1), null);
        maxBodyIndex = n - 1;
    }

    /**
     * Everything the stages will want for the body now at {@code index}, made now, when the body
     * list changes, rather than on first use: its pose and the room to place its shape there, and
     * its reach, so that a body's first contact, however late in a run, allocates nothing.
     */
    private void reserveFor(int index, Body b) {
        Pose p = poseByIndex[index];
        if (p == null) {
            p = new Pose();
            poseByIndex[index] = p;
        }
        p.reserve(b.shape());
        reach(b);
        circles.assign(index, b.shape());
    }

    private void refreshStaticIndex(List<Body> bodies) {
        int k = 0;
        boolean same = true;
        for (int i = 0, n = bodies.size(); i < n; i++) {
            Body b = bodies.get(i);
            if (b.type() == BodyType.STATIC) {
                same &= k < indexedStatics.length && indexedStatics[k] == b && indexedStaticIndexes[k] == b.index;
                k++;
            }
        }
        if (same && k == indexedStatics.length) {
            return;
        }
        indexedStatics = new Body[k];
        indexedStaticIndexes = new int[k];
        AabbSet set = new AabbSet();
        k = 0;
        for (int i = 0, n = bodies.size(); i < n; i++) {
            Body b = bodies.get(i);
            if (b.type() == BodyType.STATIC) {
                indexedStaticIndexes[k] = b.index;
                indexedStatics[k++] = b;
                travelByIndex[b.index] = 0.0;
                pairBodies.place(b.index, b);
                ShapeBounds.add(set, b.index, b.shape(), poseOf(b), 0.0);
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
                smoothByIndex[b.index] = flags[k++];
            }
        }
    }

    /** The body's current pose, in its reused {@link Pose}, and a circle's world centre there. */
    private Pose poseOf(Body b) {
        int index = b.index;
        Pose p = poseByIndex[index];
        if (p == null) {
            p = new Pose();
            poseByIndex[index] = p;
        }
        p.set(b.originX(), b.originY(), b.cos, b.sin);
        circles.place(index, p);
        return p;
    }

    /** Largest distance from the centre of mass to the shape's boundary (cached: shapes are immutable). */
    private double reach(Body b) {
        int index = b.index;
        if (!reachKnown[index]) {
            Vec2 c = b.shape().massProperties(1.0).centroid();
            reachByIndex[index] = reachOf(b.shape(), c.x(), c.y());
            reachKnown[index] = true;
        }
        return reachByIndex[index];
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
