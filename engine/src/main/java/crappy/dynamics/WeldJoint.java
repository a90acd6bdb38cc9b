package crappy.dynamics;

/**
 * A weld ({@link WeldJointDef}): the point constraint and the angle constraint solved together as
 * one 3×3 system (Cramer's rule), so neither undoes the other within a pass. When neither body can
 * turn the angular row is empty and the point constraint is solved alone.
 *
 * <p>Impulses ({@link #impulses()}): x, y, angular (this iteration's position corrections over h).
 */
final class WeldJoint extends Joint {
    private final double referenceAngle;
    private double impulseX;
    private double impulseY;
    private double impulseZ;
    private final double[] solved = new double[3];

    WeldJoint(int id, WeldJointDef def) {
        super(id, def, localX(def.bodyA(), def.anchor().x(), def.anchor().y()),
                localY(def.bodyA(), def.anchor().x(), def.anchor().y()),
                localX(def.bodyB(), def.anchor().x(), def.anchor().y()),
                localY(def.bodyB(), def.anchor().x(), def.anchor().y()));
        this.referenceAngle = def.bodyB().angle - def.bodyA().angle;
    }

    @Override
    public JointKind kind() {
        return JointKind.WELD;
    }

    @Override
    public double[] impulses() {
        return new double[] {impulseX, impulseY, impulseZ};
    }

    @Override
    void setImpulses(double[] v) {
        impulseX = v[0];
        impulseY = v[1];
        impulseZ = v[2];
    }

    @Override
    void prepareConstraint(double h) {
        impulseX = 0.0;
        impulseY = 0.0;
        impulseZ = 0.0;
    }

    /** Nothing to warm-start: a weld is held by position corrections alone. */
    @Override
    void warmStart(double ratio) {
    }

    @Override
    void solveVelocity(double h) {
    }

    @Override
    void solvePosition(double h) {
        computeArms();
        double cx = bodyB.cx + rBx - bodyA.cx - rAx;
        double cy = bodyB.cy + rBy - bodyA.cy - rAy;
        double ca = bodyB.angle - bodyA.angle - referenceAngle;
        solve(cx, cy, ca);
        applyCorrection(-solved[0], -solved[1], -solved[2]);
        impulseX -= solved[0] / h;
        impulseY -= solved[1] / h;
        impulseZ -= solved[2] / h;
    }

    /** K·x = b for the weld's 3×3 effective mass into {@link #solved}; the 2×2 point system when nothing turns. */
    private void solve(double bx, double by, double bz) {
        if (iA + iB == 0.0) {
            solvePoint(bx, by);
            solved[0] = solvedX;
            solved[1] = solvedY;
            solved[2] = 0.0;
            return;
        }
        double k11 = pointK11();
        double k12 = pointK12();
        double k22 = pointK22();
        double k13 = -qAy * iA - qBy * iB;
        double k23 = qAx * iA + qBx * iB;
        double k33 = iA + iB;
        // columns e1 = (k11, k12, k13), e2 = (k12, k22, k23), e3 = (k13, k23, k33); det = e1 · (e2 × e3)
        double cx = k22 * k33 - k23 * k23;
        double cy = k23 * k13 - k12 * k33;
        double cz = k12 * k23 - k22 * k13;
        double det = k11 * cx + k12 * cy + k13 * cz;
        if (det != 0.0) {
            det = 1.0 / det;
        }
        solved[0] = det * (bx * cx + by * cy + bz * cz);
        // x2 = det · e1 · (b × e3), x3 = det · e1 · (e2 × b)
        double bx3 = by * k33 - bz * k23;
        double by3 = bz * k13 - bx * k33;
        double bz3 = bx * k23 - by * k13;
        solved[1] = det * (k11 * bx3 + k12 * by3 + k13 * bz3);
        double ex = k22 * bz - k23 * by;
        double ey = k23 * bx - k12 * bz;
        double ez = k12 * by - k22 * bx;
        solved[2] = det * (k11 * ex + k12 * ey + k13 * ez);
    }
}
