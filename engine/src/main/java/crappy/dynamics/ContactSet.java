package crappy.dynamics;

import crappy.collision.Manifold;
import java.util.Arrays;

/**
 * One iteration's contacts, in pair (id) order: what the narrow phase found ({@link #add}) and what
 * the callbacks and the sleep stage read. Each contact is coloured as it is added
 * ({@link ContactColours}) and so has its place, {@link #record}, among the solver's
 * colour-ordered {@link ContactConstraints}, where prepare writes its constraint once and every
 * solver stage updates it in place. Nothing is copied from one stage's layout into another's.
 *
 * <p>Layout. Per contact ({@code k}) and per point ({@code k * MAX_POINTS + i}) primitive columns:
 * the geometry (normal, arms, separations), material, keys, warm-start anchors and flags. Arrays
 * grow and are reused, so a steady scene allocates nothing.
 *
 * <p>Material combining rule: friction is the geometric mean √(μA·μB), so a frictionless surface
 * makes any contact frictionless and equal surfaces keep their own μ; restitution is the larger
 * of the two, so a bouncy ball bounces on anything. Both are per body (one shape per body).
 */
final class ContactSet {
    static final int MAX_POINTS = Manifold.MAX_POINTS;

    int count;
    /** The colours of the contacts added so far. */
    final ContactColours colours = new ContactColours();
    // per contact
    Body[] bodyA = new Body[16];
    Body[] bodyB = new Body[16];
    /** (a.id << 32) | b.id, with a.id < b.id: the key of the pair in id order. */
    long[] pairKey = new long[16];
    int[] pointCount = new int[16];
    /** Either body is intangible: detected and reported, never pushed. */
    boolean[] sensorOnly = new boolean[16];
    /** Any point touched (separation <= 0) or received an impulse during this iteration. */
    boolean[] touching = new boolean[16];
    double[] restitution = new double[16];
    double[] friction = new double[16];
    /** Penetration left uncorrected: the smaller of the two bodies' {@link ContactSolver#slopFor} values. */
    double[] slop = new double[16];
    double[] normalX = new double[16];
    double[] normalY = new double[16];
    /** The contact's colour group ({@link ContactColours}) and its rank in it, assigned by {@link #add}. */
    int[] colour = new int[16];
    int[] rank = new int[16];
    /** The contact's constraint in {@link ContactConstraints}, set by its layout. */
    int[] record = new int[16];
    // per point
    int[] featureId = new int[16 * MAX_POINTS];
    double[] separation = new double[16 * MAX_POINTS];
    /** Contact point relative to each centre of mass, world axes. */
    double[] rAx = new double[16 * MAX_POINTS];
    double[] rAy = new double[16 * MAX_POINTS];
    double[] rBx = new double[16 * MAX_POINTS];
    double[] rBy = new double[16 * MAX_POINTS];
    /** The narrow phase's world point, kept only for {@link ContactReadout}: the solver never reads it. */
    double[] worldX = new double[16 * MAX_POINTS];
    double[] worldY = new double[16 * MAX_POINTS];
    boolean[] vertexPoint = new boolean[16 * MAX_POINTS];
    /** Normal relative velocity before solving: the approach this iteration's motion was made at (allowances). */
    double[] approachVelocity = new double[16 * MAX_POINTS];
    /** Friction anchors in each body's frame (about its centre of mass), valid when {@link #anchored}. */
    double[] anchorAx = new double[16 * MAX_POINTS];
    double[] anchorAy = new double[16 * MAX_POINTS];
    double[] anchorBx = new double[16 * MAX_POINTS];
    double[] anchorBy = new double[16 * MAX_POINTS];
    boolean[] anchored = new boolean[16 * MAX_POINTS];
    boolean[] sliding = new boolean[16 * MAX_POINTS];

    static double mixFriction(double fa, double fb) {
        return Math.sqrt(fa * fb);
    }

    static double mixRestitution(double ea, double eb) {
        return Math.max(ea, eb);
    }

    /** Empties the set (and its colours) for the next narrow-phase pass. */
    void clear() {
        colours.clear();
        count = 0;
    }

    /**
     * Appends the contact of {@code m} between {@code a} (lower id) and {@code b}: its geometry,
     * material and colour, with no anchor.
     */
    void add(Body a, Body b, Manifold m) {
        if (count == pairKey.length) {
            grow(2 * count);
        }
        int k = count++;
        bodyA[k] = a;
        bodyB[k] = b;
        pairKey[k] = ((long) a.id() << 32) | (b.id() & 0xffffffffL);
        boolean sensor = a.isIntangible() || b.isIntangible();
        sensorOnly[k] = sensor;
        touching[k] = false;
        int group = colours.assign(a, b, !sensor && (a.solverMovable() || b.solverMovable()));
        colour[k] = group;
        rank[k] = colours.nextRank(group);
        friction[k] = mixFriction(a.friction(), b.friction());
        restitution[k] = mixRestitution(a.restitution(), b.restitution());
        slop[k] = Math.min(a.slop, b.slop);
        normalX[k] = m.normalX();
        normalY[k] = m.normalY();
        int n = m.pointCount();
        pointCount[k] = n;
        for (int i = 0; i < n; i++) {
            int q = k * MAX_POINTS + i;
            featureId[q] = m.featureId(i);
            worldX[q] = m.pointX(i);
            worldY[q] = m.pointY(i);
            vertexPoint[q] = m.isVertexPoint(i);
            separation[q] = m.separation(i);
            rAx[q] = m.pointX(i) - a.centerX();
            rAy[q] = m.pointY(i) - a.centerY();
            rBx[q] = m.pointX(i) - b.centerX();
            rBy[q] = m.pointY(i) - b.centerY();
            anchored[q] = false;
            sliding[q] = false;
        }
    }

    private void grow(int n) {
        bodyA = Arrays.copyOf(bodyA, n);
        bodyB = Arrays.copyOf(bodyB, n);
        pairKey = Arrays.copyOf(pairKey, n);
        pointCount = Arrays.copyOf(pointCount, n);
        sensorOnly = Arrays.copyOf(sensorOnly, n);
        touching = Arrays.copyOf(touching, n);
        restitution = Arrays.copyOf(restitution, n);
        friction = Arrays.copyOf(friction, n);
        slop = Arrays.copyOf(slop, n);
        normalX = Arrays.copyOf(normalX, n);
        normalY = Arrays.copyOf(normalY, n);
        colour = Arrays.copyOf(colour, n);
        rank = Arrays.copyOf(rank, n);
        record = Arrays.copyOf(record, n);
        int points = n * MAX_POINTS;
        featureId = Arrays.copyOf(featureId, points);
        separation = Arrays.copyOf(separation, points);
        rAx = Arrays.copyOf(rAx, points);
        rAy = Arrays.copyOf(rAy, points);
        rBx = Arrays.copyOf(rBx, points);
        rBy = Arrays.copyOf(rBy, points);
        worldX = Arrays.copyOf(worldX, points);
        worldY = Arrays.copyOf(worldY, points);
        vertexPoint = Arrays.copyOf(vertexPoint, points);
        approachVelocity = Arrays.copyOf(approachVelocity, points);
        anchorAx = Arrays.copyOf(anchorAx, points);
        anchorAy = Arrays.copyOf(anchorAy, points);
        anchorBx = Arrays.copyOf(anchorBx, points);
        anchorBy = Arrays.copyOf(anchorBy, points);
        anchored = Arrays.copyOf(anchored, points);
        sliding = Arrays.copyOf(sliding, points);
    }
}
