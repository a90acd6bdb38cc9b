package crappy.dynamics;

/**
 * A hinge ({@link RevoluteJointDef}). Velocity pass: the motor only. Position pass: the violated
 * limit (a one-sided angular correction; a body that turned past a limit is turned back onto it
 * and, through the stage's velocity update, stops there), then the point constraint (2×2), each
 * fully corrected up to the per-pass bound.
 *
 * <p>Impulses ({@link #impulses()}): point x, point y (the position corrections of this iteration
 * over h), motor (warm-started), lower limit, upper limit (this iteration's, over h).
 */
final class RevoluteJoint extends Joint {
    private final RevoluteJointDef def;
    /** Relative angle (B − A) at creation: the joint's angle is measured from it. */
    private final double referenceAngle;
    private double impulseX;
    private double impulseY;
    private double motorImpulse;
    private double lowerImpulse;
    private double upperImpulse;
    private double axialMass;

    RevoluteJoint(int id, RevoluteJointDef def) {
        super(id, def, localX(def.bodyA(), def.anchor().x(), def.anchor().y()),
                localY(def.bodyA(), def.anchor().x(), def.anchor().y()),
                localX(def.bodyB(), def.anchor().x(), def.anchor().y()),
                localY(def.bodyB(), def.anchor().x(), def.anchor().y()));
        this.def = def;
        this.referenceAngle = def.bodyB().angle - def.bodyA().angle;
    }

    @Override
    public JointKind kind() {
        return JointKind.REVOLUTE;
    }

    /** The hinge angle: B's angle minus A's, less its value at creation. */
    public double jointAngle() {
        return bodyB.angle - bodyA.angle - referenceAngle;
    }

    @Override
    public double[] impulses() {
        return new double[] {impulseX, impulseY, motorImpulse, lowerImpulse, upperImpulse};
    }

    @Override
    void setImpulses(double[] v) {
        impulseX = v[0];
        impulseY = v[1];
        motorImpulse = v[2];
        lowerImpulse = v[3];
        upperImpulse = v[4];
    }

    @Override
    void prepareConstraint(double h) {
        double sum = iA + iB;
        axialMass = sum > 0.0 ? 1.0 / sum : 0.0;
        if (!def.motor()) {
            motorImpulse = 0.0;
        }
        impulseX = 0.0;
        impulseY = 0.0;
        lowerImpulse = 0.0;
        upperImpulse = 0.0;
    }

    @Override
    void warmStart(double ratio) {
        motorImpulse *= ratio;
        applyImpulse(0.0, 0.0, motorImpulse);
    }

    /** The motor: relative angular velocity towards its speed, the impulse within ±maxTorque·h. */
    @Override
    void solveVelocity(double h) {
        if (def.motor() && axialMass > 0.0) {
            double cdot = bodyB.w - bodyA.w - def.motorSpeed();
            double max = def.maxMotorTorque() * h;
            double old = motorImpulse;
            motorImpulse = VelocityPasses.clampSymmetric(old - axialMass * cdot, max);
            double impulse = motorImpulse - old;
            bodyA.w -= iA * impulse;
            bodyB.w += iB * impulse;
        }
    }

    @Override
    void solvePosition(double h) {
        if (def.limited() && axialMass > 0.0) {
            correctLimit(h);
        }
        computeArms();
        double cx = bodyB.cx + rBx - bodyA.cx - rAx;
        double cy = bodyB.cy + rBy - bodyA.cy - rAy;
        solvePoint(cx, cy);
        applyCorrection(-solvedX, -solvedY, 0.0);
        impulseX -= solvedX / h;
        impulseY -= solvedY / h;
    }

    /** Turns the bodies back within the limits (or onto them when they are equal). */
    private void correctLimit(double h) {
        double a = jointAngle();
        double c = 0.0;
        if (def.lowerAngle() == def.upperAngle()) {
            c = VelocityPasses.clampSymmetric(a - def.lowerAngle(), MAX_ANGULAR_CORRECTION);
        } else if (a < def.lowerAngle()) {
            c = Math.max(a - def.lowerAngle(), -MAX_ANGULAR_CORRECTION);
        } else if (a > def.upperAngle()) {
            c = Math.min(a - def.upperAngle(), MAX_ANGULAR_CORRECTION);
        }
        if (c != 0.0) {
            double impulse = -axialMass * c;
            bodyA.moveBy(0.0, 0.0, -iA * impulse);
            bodyB.moveBy(0.0, 0.0, iB * impulse);
            if (impulse > 0.0) {
                lowerImpulse += impulse / h;
            } else {
                upperImpulse -= impulse / h;
            }
        }
    }
}
