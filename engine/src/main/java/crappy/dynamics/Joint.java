package crappy.dynamics;

/**
 * A constraint between two bodies, solved by the joint stage ({@link Joints}) after the contacts
 * of every iteration (docs/joints.md): impulses on the velocities for what acts through velocity
 * (motors, soft springs), then non-linear Gauss–Seidel on the positions for what is rigid, whose
 * displacement over the iteration becomes velocity (position-based, as SHAKE does: a rigid joint
 * then neither drifts apart nor bleeds energy). Every kind speaks the same verbs, in this order per
 * iteration: {@link #prepare} (arms, effective masses), {@link #warmStart} (the velocity impulses
 * of the last iteration), {@link #solveVelocity} (once per velocity pass) and
 * {@link #solvePosition} (once per position pass).
 *
 * <p>Anchors are held in each body's local coordinates (relative to its origin), so a joint reads
 * only its bodies' poses and velocities. The accumulated impulses are the joint's state: they
 * warm-start the next iteration, so a captured world carries them ({@link JointState}).
 */
public abstract sealed class Joint permits RevoluteJoint, DistanceJoint, WeldJoint {
    /** Most position correction per pass (m): a joint pulled far apart closes over several iterations, not in one jump. */
    static final double MAX_LINEAR_CORRECTION = 0.2;
    /** Most angular correction per pass (rad, 8°), for the same reason. */
    static final double MAX_ANGULAR_CORRECTION = 8.0 * Math.PI / 180.0;

    private final int id;
    private final JointDef def;
    final Body bodyA;
    final Body bodyB;
    final double localAx;
    final double localAy;
    final double localBx;
    final double localBy;
    boolean inWorld;

    // Scratch of one iteration, written by prepare: inverse masses and lever arms (centre of mass to anchor).
    double mA;
    double mB;
    double iA;
    double iB;
    double rAx;
    double rAy;
    double rBx;
    double rBy;

    Joint(int id, JointDef def, double localAx, double localAy, double localBx, double localBy) {
        this.id = id;
        this.def = def;
        this.bodyA = def.bodyA();
        this.bodyB = def.bodyB();
        this.localAx = localAx;
        this.localAy = localAy;
        this.localBx = localBx;
        this.localBy = localBy;
    }

    /** The local coordinates of world point (x, y) on {@code b}: R(−angle)·(p − origin). */
    static double localX(Body b, double x, double y) {
        return b.cos * (x - b.originX()) + b.sin * (y - b.originY());
    }

    static double localY(Body b, double x, double y) {
        return -b.sin * (x - b.originX()) + b.cos * (y - b.originY());
    }

    public int id() {
        return id;
    }

    public JointDef def() {
        return def;
    }

    public abstract JointKind kind();

    public Body bodyA() {
        return bodyA;
    }

    public Body bodyB() {
        return bodyB;
    }

    public boolean collisionsEnabled() {
        return def.collide();
    }

    /** True while the joint is in the world. */
    public boolean isInWorld() {
        return inWorld;
    }

    /** The other body of this joint. */
    Body other(Body b) {
        return b == bodyA ? bodyB : bodyA;
    }

    /** World x of the anchor on bodyA. */
    public double worldAnchorAX() {
        return bodyA.originX() + bodyA.cos * localAx - bodyA.sin * localAy;
    }

    public double worldAnchorAY() {
        return bodyA.originY() + bodyA.sin * localAx + bodyA.cos * localAy;
    }

    public double worldAnchorBX() {
        return bodyB.originX() + bodyB.cos * localBx - bodyB.sin * localBy;
    }

    public double worldAnchorBY() {
        return bodyB.originY() + bodyB.sin * localBx + bodyB.cos * localBy;
    }

    /** The accumulated impulses, in the kind's own order (see each kind); a copy. */
    public abstract double[] impulses();

    /** Puts back impulses captured by {@link #impulses()}. */
    abstract void setImpulses(double[] values);

    /** Whether the stage has anything to do: some body can move and is awake. */
    boolean active() {
        boolean a = !bodyA.asleep && (bodyA.solverInverseMass() != 0.0 || bodyA.solverInverseInertia() != 0.0);
        boolean b = !bodyB.asleep && (bodyB.solverInverseMass() != 0.0 || bodyB.solverInverseInertia() != 0.0);
        return a || b;
    }

    /** Start of the joint stage of an iteration of length {@code h}: masses, arms, effective masses. */
    final void prepare(double h) {
        mA = bodyA.solverInverseMass();
        mB = bodyB.solverInverseMass();
        iA = bodyA.solverInverseInertia();
        iB = bodyB.solverInverseInertia();
        computeArms();
        prepareConstraint(h);
    }

    /** The arms from each centre of mass to its anchor at the bodies' current orientation. */
    final void computeArms() {
        double ax = localAx - bodyA.localCx;
        double ay = localAy - bodyA.localCy;
        rAx = bodyA.cos * ax - bodyA.sin * ay;
        rAy = bodyA.sin * ax + bodyA.cos * ay;
        double bx = localBx - bodyB.localCx;
        double by = localBy - bodyB.localCy;
        rBx = bodyB.cos * bx - bodyB.sin * by;
        rBy = bodyB.sin * bx + bodyB.cos * by;
    }

    abstract void prepareConstraint(double h);

    /** Applies the impulses accumulated so far, scaled by {@code ratio} (this iteration's length over the last one's). */
    abstract void warmStart(double ratio);

    abstract void solveVelocity(double h);

    /** One position pass; {@code h} converts the corrections into the impulses reported. */
    abstract void solvePosition(double h);

    /** −P (and −angular) to A at its anchor, +P (and +angular) to B: the impulse pair of every joint. */
    final void applyImpulse(double px, double py, double angular) {
        bodyA.vx -= mA * px;
        bodyA.vy -= mA * py;
        bodyA.w -= iA * (rAx * py - rAy * px + angular);
        bodyB.vx += mB * px;
        bodyB.vy += mB * py;
        bodyB.w += iB * (rBx * py - rBy * px + angular);
    }

    /** As {@link #applyImpulse} on the positions, at the correction arms: moves A back and B forward. */
    final void applyCorrection(double px, double py, double angular) {
        if (mA != 0.0 || iA != 0.0) {
            bodyA.moveBy(-mA * px, -mA * py, -iA * (qAx * py - qAy * px + angular));
        }
        if (mB != 0.0 || iB != 0.0) {
            bodyB.moveBy(mB * px, mB * py, iB * (qBx * py - qBy * px + angular));
        }
    }

    /** Relative velocity of B's anchor with respect to A's, x. */
    final double relativeVelocityX() {
        return bodyB.vx - bodyB.w * rBy - bodyA.vx + bodyA.w * rAy;
    }

    final double relativeVelocityY() {
        return bodyB.vy + bodyB.w * rBx - bodyA.vy - bodyA.w * rAx;
    }

    // Correction arms: the lever arms at the start of the iteration, along which position passes push.
    double qAx;
    double qAy;
    double qBx;
    double qBy;
    /** Centre of mass of each body at the start of the iteration (its current one when the stage does not move it). */
    double earlierAx;
    double earlierAy;
    double earlierBx;
    double earlierBy;

    /** Before the position passes: the correction arms and centres at the start of the iteration ({@link JointBodies}). */
    final void prepareCorrection(JointBodies bodies) {
        int sa = bodies.slotOf(bodyA);
        int sb = bodies.slotOf(bodyB);
        double ax = localAx - bodyA.localCx;
        double ay = localAy - bodyA.localCy;
        double ca = sa < 0 ? bodyA.cos : bodies.earlierCos(sa);
        double na = sa < 0 ? bodyA.sin : bodies.earlierSin(sa);
        qAx = ca * ax - na * ay;
        qAy = na * ax + ca * ay;
        earlierAx = sa < 0 ? bodyA.cx : bodies.earlierX(sa);
        earlierAy = sa < 0 ? bodyA.cy : bodies.earlierY(sa);
        double bx = localBx - bodyB.localCx;
        double by = localBy - bodyB.localCy;
        double cb = sb < 0 ? bodyB.cos : bodies.earlierCos(sb);
        double nb = sb < 0 ? bodyB.sin : bodies.earlierSin(sb);
        qBx = cb * bx - nb * by;
        qBy = nb * bx + cb * by;
        earlierBx = sb < 0 ? bodyB.cx : bodies.earlierX(sb);
        earlierBy = sb < 0 ? bodyB.cy : bodies.earlierY(sb);
    }

    // The point constraint's effective mass K (2×2, symmetric) at the correction arms: B's anchor on A's.

    final double pointK11() {
        return mA + mB + iA * qAy * qAy + iB * qBy * qBy;
    }

    final double pointK12() {
        return -iA * qAx * qAy - iB * qBx * qBy;
    }

    final double pointK22() {
        return mA + mB + iA * qAx * qAx + iB * qBx * qBx;
    }

    /** Solves K·x = (bx, by) for the point constraint's K into {@link #solvedX}, {@link #solvedY} (0 when K is singular). */
    final void solvePoint(double bx, double by) {
        double k11 = pointK11();
        double k12 = pointK12();
        double k22 = pointK22();
        double det = k11 * k22 - k12 * k12;
        if (det != 0.0) {
            det = 1.0 / det;
        }
        solvedX = det * (k22 * bx - k12 * by);
        solvedY = det * (k11 * by - k12 * bx);
    }

    /** The result of {@link #solvePoint}. */
    double solvedX;
    double solvedY;

    @Override
    public String toString() {
        return kind().name().toLowerCase(java.util.Locale.ROOT) + " joint " + id + " (body " + bodyA.id() + ", body "
                + bodyB.id() + ")";
    }
}
