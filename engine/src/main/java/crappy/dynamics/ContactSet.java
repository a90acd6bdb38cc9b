package crappy.dynamics;

import crappy.collision.CirclePair;
import crappy.collision.Manifold;
import java.util.Arrays;

/**
 * One iteration's contacts, in pair (id) order: the one representation every contact stage works
 * on. The narrow phase writes each contact's geometry ({@link #add}); the solver prepares, solves
 * and corrects it in place ({@link ContactSolver}); the callbacks and the sleep stage read which
 * bodies touched. Nothing is copied from one stage's layout into another's, except by the soft
 * step, whose many sweeps per iteration read the solvable contacts prepared straight into its
 * packed constraints ({@link SoftConstraints}), and whose finish sweep writes their impulses back once.
 *
 * <p>Layout. Everything the solver's repeated passes read sits in one flat array, {@link #data},
 * contact after contact ({@link #STRIDE} values each: a header, then {@link #POINT_STRIDE} values
 * per point), because those passes are the hot loops (the same contacts are swept many times per
 * iteration). Values only the once-per-iteration stages read (bodies, keys, warm-start anchors,
 * flags) sit in their own arrays, per contact or per point ({@code k * MAX_POINTS + i}). Arrays
 * grow and are reused, so a steady scene allocates nothing.
 *
 * <p>Material combining rule: friction is the geometric mean √(μA·μB), so a frictionless surface
 * makes any contact frictionless and equal surfaces keep their own μ; restitution is the larger
 * of the two, so a bouncy ball bounces on anything. Both are per body (one shape per body).
 */
final class ContactSet {
    static final int MAX_POINTS = Manifold.MAX_POINTS;
    // per contact: masses, normal, friction, slop; then per point the values below
    static final int INV_MASS_A = 0;
    static final int INV_MASS_B = 1;
    static final int INV_INERTIA_A = 2;
    static final int INV_INERTIA_B = 3;
    static final int NORMAL_X = 4;
    static final int NORMAL_Y = 5;
    static final int FRICTION = 6;
    /** Penetration left uncorrected: the smaller of the two bodies' {@link ContactSolver#slopFor} values. */
    static final int SLOP = 7;
    /** Inverse mass times the tangent and normal components, per body: an impulse's push. */
    static final int PUSH_TAX = 8;
    static final int PUSH_TAY = 9;
    static final int PUSH_TBX = 10;
    static final int PUSH_TBY = 11;
    static final int PUSH_NAX = 12;
    static final int PUSH_NAY = 13;
    static final int PUSH_NBX = 14;
    static final int PUSH_NBY = 15;
    /**
     * Two-point contacts: 1.0 when their normal impulses are solved together, the 2×2 effective
     * mass K (K11, K12, K22) and its inverse (M11, M12, M22).
     */
    static final int BLOCK = 16;
    static final int K11 = 17;
    static final int K12 = 18;
    static final int K22 = 19;
    static final int M11 = 20;
    static final int M12 = 21;
    static final int M22 = 22;
    static final int HEADER = 24;
    /** Contact point relative to each centre of mass, world axes. */
    static final int R_AX = 0;
    static final int R_AY = 1;
    static final int R_BX = 2;
    static final int R_BY = 3;
    static final int NORMAL_MASS = 4;
    static final int TANGENT_MASS = 5;
    /** Accumulated impulses: warm-started from the last iteration, clamped in total (not per pass). */
    static final int NORMAL_IMPULSE = 6;
    static final int TANGENT_IMPULSE = 7;
    static final int MAX_NORMAL_IMPULSE = 8;
    /** How fast the point may still approach in the velocity passes ({@link ContactSolver#allowance}). */
    static final int ALLOWANCE = 9;
    static final int SEPARATION = 10;
    /** Tangential slip since static friction last held, measured between the anchored material points. */
    static final int SLIP = 11;
    /** 1.0 while a static-friction anchor holds (anchored and not sliding), else 0.0. */
    static final int HOLDING = 12;
    /** Inverse inertia times r × t and r × n for each body: how an impulse along t or n turns it. */
    static final int TURN_TA = 13;
    static final int TURN_TB = 14;
    static final int TURN_NA = 15;
    static final int TURN_NB = 16;
    /** r × t and r × n for each body: how its spin moves the point along t or n. */
    static final int ARM_TA = 17;
    static final int ARM_TB = 18;
    static final int ARM_NA = 19;
    static final int ARM_NB = 20;
    static final int POINT_STRIDE = 21;
    static final int STRIDE = HEADER + MAX_POINTS * POINT_STRIDE;

    double[] data = new double[16 * STRIDE];
    int count;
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
    /** Each body's slot in {@link SolverBodies}, for contacts the solver pushes on. */
    int[] slotA = new int[16];
    int[] slotB = new int[16];
    /**
     * Whether the solver can move each body (a solver inverse mass or inertia above zero), set by
     * prepare: the passes never write an immovable body's velocity, so contacts sharing a floor do
     * not wait on each other's writes to it.
     */
    boolean[] movesA = new boolean[16];
    boolean[] movesB = new boolean[16];
    // per point
    int[] featureId = new int[16 * MAX_POINTS];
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

    /** Empties the set for the next narrow-phase pass. */
    void clear() {
        count = 0;
    }

    /**
     * Room for {@code n} contacts: a pass that knows its bound (one contact per candidate pair)
     * grows the arrays once, where growing by doubling from {@link #add} would copy them once per
     * doubling. The room is a power-of-two multiple of the present one, as doubling would reach.
     */
    void reserve(int n) {
        int cap = pairKey.length;
        if (cap < n) {
            while (cap < n) {
                cap *= 2;
            }
            grow(cap);
        }
    }

    /** Offset of contact {@code k}'s point {@code i} in {@link #data}. */
    static int point(int k, int i) {
        return k * STRIDE + HEADER + i * POINT_STRIDE;
    }

    /**
     * Appends the contact of {@code m} between {@code a} (lower id) and {@code b}, at body indexes
     * {@code ia} and {@code ib} of {@code t}, which gives their material and centres: its geometry
     * and material, with every impulse at zero and no anchor.
     */
    void add(Body a, Body b, int ia, int ib, PairBodies t, Manifold m) {
        int n = m.pointCount();
        int k = begin(a, b, ia, ib, t, m.normalX(), m.normalY(), n);
        for (int i = 0; i < n; i++) {
            putPoint(k, i, ia, ib, t, m.pointX(i), m.pointY(i), m.separation(i), m.featureId(i), m.isVertexPoint(i));
        }
    }

    /**
     * Appends the one-point contact of circles {@code a} (lower id) and {@code b}, written straight
     * from {@code c}: what {@link #add} makes of the same contact as a manifold (feature id 0, not
     * a vertex point).
     */
    void addCircles(Body a, Body b, int ia, int ib, PairBodies t, CirclePair c) {
        int k = begin(a, b, ia, ib, t, c.normalX(), c.normalY(), 1);
        putPoint(k, 0, ia, ib, t, c.pointX(), c.pointY(), c.separation(), 0, false);
    }

    /** Appends contact {@code k} = the current count: bodies, key, material and normal; returns k. */
    private int begin(Body a, Body b, int ia, int ib, PairBodies t, double normalX, double normalY, int points) {
        if (count == pairKey.length) {
            grow(2 * count);
        }
        int k = count++;
        int base = k * STRIDE;
        bodyA[k] = a;
        bodyB[k] = b;
        pairKey[k] = ((long) t.id(ia) << 32) | (t.id(ib) & 0xffffffffL);
        sensorOnly[k] = t.intangible(ia) || t.intangible(ib);
        touching[k] = false;
        data[base + FRICTION] = mixFriction(t.friction(ia), t.friction(ib));
        restitution[k] = mixRestitution(t.restitution(ia), t.restitution(ib));
        data[base + SLOP] = Math.min(t.slop(ia), t.slop(ib));
        data[base + NORMAL_X] = normalX;
        data[base + NORMAL_Y] = normalY;
        pointCount[k] = points;
        return k;
    }

    /** Point {@code i} of contact {@code k}: where it is, relative to each centre of mass, with no impulse and no anchor. */
    private void putPoint(int k, int i, int ia, int ib, PairBodies t, double x, double y, double separation,
            int feature, boolean vertex) {
        int p = point(k, i);
        int q = k * MAX_POINTS + i;
        featureId[q] = feature;
        worldX[q] = x;
        worldY[q] = y;
        vertexPoint[q] = vertex;
        data[p + SEPARATION] = separation;
        data[p + R_AX] = x - t.centreX(ia);
        data[p + R_AY] = y - t.centreY(ia);
        data[p + R_BX] = x - t.centreX(ib);
        data[p + R_BY] = y - t.centreY(ib);
        data[p + NORMAL_IMPULSE] = 0.0;
        data[p + TANGENT_IMPULSE] = 0.0;
        data[p + MAX_NORMAL_IMPULSE] = 0.0;
        data[p + SLIP] = 0.0;
        anchored[q] = false;
        sliding[q] = false;
    }

    private void grow(int n) {
        data = Arrays.copyOf(data, n * STRIDE);
        bodyA = Arrays.copyOf(bodyA, n);
        bodyB = Arrays.copyOf(bodyB, n);
        pairKey = Arrays.copyOf(pairKey, n);
        pointCount = Arrays.copyOf(pointCount, n);
        sensorOnly = Arrays.copyOf(sensorOnly, n);
        touching = Arrays.copyOf(touching, n);
        restitution = Arrays.copyOf(restitution, n);
        slotA = Arrays.copyOf(slotA, n);
        slotB = Arrays.copyOf(slotB, n);
        movesA = Arrays.copyOf(movesA, n);
        movesB = Arrays.copyOf(movesB, n);
        int points = n * MAX_POINTS;
        featureId = Arrays.copyOf(featureId, points);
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
