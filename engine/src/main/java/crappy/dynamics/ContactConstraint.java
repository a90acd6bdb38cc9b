package crappy.dynamics;

import crappy.collision.Manifold;

/**
 * One touching (or about to touch) pair of bodies for one iteration: its manifold, the combined
 * material, and the solver's per-point working values. Objects are reused from iteration to
 * iteration by index (no pool with borrow and return), so a steady scene allocates nothing.
 *
 * <p>Material combining rule: friction is the geometric mean √(μA·μB), so a frictionless surface
 * makes any contact frictionless and equal surfaces keep their own μ; restitution is the larger
 * of the two, so a bouncy ball bounces on anything. Both are per body (one shape per body).
 */
final class ContactConstraint {
    static final int MAX_POINTS = Manifold.MAX_POINTS;

    Body a;
    Body b;
    /** (a.id << 32) | b.id, with a.id < b.id: the key of the pair in id order. */
    long pairKey;
    /** Either body is intangible: detected and reported, never pushed. */
    boolean sensorOnly;
    /** Any point touched (separation <= 0) or received an impulse during this iteration. */
    boolean touching;
    double friction;
    double restitution;
    /** Penetration left uncorrected: the smaller of the two bodies' {@link ContactSolver#slopFor} values. */
    double slop;
    double invMassA;
    double invMassB;
    double invInertiaA;
    double invInertiaB;
    double nx;
    double ny;
    int pointCount;
    final int[] featureId = new int[MAX_POINTS];
    final boolean[] vertexPoint = new boolean[MAX_POINTS];
    final double[] separation = new double[MAX_POINTS];
    /** Contact point relative to each centre of mass, world axes. */
    final double[] rAx = new double[MAX_POINTS];
    final double[] rAy = new double[MAX_POINTS];
    final double[] rBx = new double[MAX_POINTS];
    final double[] rBy = new double[MAX_POINTS];
    final double[] normalMass = new double[MAX_POINTS];
    final double[] tangentMass = new double[MAX_POINTS];
    /** Accumulated impulses: warm-started from the last iteration, clamped in total (not per pass). */
    final double[] normalImpulse = new double[MAX_POINTS];
    final double[] tangentImpulse = new double[MAX_POINTS];
    final double[] maxNormalImpulse = new double[MAX_POINTS];
    /** Normal relative velocity before solving: what restitution reflects. */
    final double[] approachVelocity = new double[MAX_POINTS];
    /** Tangential slip since static friction last held, measured between the anchored material points. */
    final double[] slip = new double[MAX_POINTS];
    /** Friction anchors in each body's frame (about its centre of mass), valid when {@link #anchored}. */
    final double[] anchorAx = new double[MAX_POINTS];
    final double[] anchorAy = new double[MAX_POINTS];
    final double[] anchorBx = new double[MAX_POINTS];
    final double[] anchorBy = new double[MAX_POINTS];
    final boolean[] anchored = new boolean[MAX_POINTS];
    final boolean[] sliding = new boolean[MAX_POINTS];

    /** Tangent direction: the normal turned 90° clockwise. */
    double tx() {
        return ny;
    }

    double ty() {
        return -nx;
    }

    static double mixFriction(double fa, double fb) {
        return Math.sqrt(fa * fb);
    }

    static double mixRestitution(double ea, double eb) {
        return Math.max(ea, eb);
    }

    /** Takes the geometry of {@code m} for bodies {@code a} (lower id) and {@code b}. */
    void set(Body bodyA, Body bodyB, Manifold m) {
        a = bodyA;
        b = bodyB;
        pairKey = ((long) bodyA.id() << 32) | (bodyB.id() & 0xffffffffL);
        sensorOnly = bodyA.isIntangible() || bodyB.isIntangible();
        touching = false;
        friction = mixFriction(bodyA.friction(), bodyB.friction());
        restitution = mixRestitution(bodyA.restitution(), bodyB.restitution());
        slop = Math.min(bodyA.slop, bodyB.slop);
        nx = m.normalX();
        ny = m.normalY();
        pointCount = m.pointCount();
        for (int i = 0; i < pointCount; i++) {
            featureId[i] = m.featureId(i);
            vertexPoint[i] = m.isVertexPoint(i);
            separation[i] = m.separation(i);
            rAx[i] = m.pointX(i) - bodyA.centerX();
            rAy[i] = m.pointY(i) - bodyA.centerY();
            rBx[i] = m.pointX(i) - bodyB.centerX();
            rBy[i] = m.pointY(i) - bodyB.centerY();
            normalImpulse[i] = 0.0;
            tangentImpulse[i] = 0.0;
            maxNormalImpulse[i] = 0.0;
            slip[i] = 0.0;
            anchored[i] = false;
            sliding[i] = false;
        }
    }
}
