package crappy.dynamics;

import crappy.math.DMath;

/**
 * A rod between two anchors ({@link DistanceJointDef}). Rigid: the position pass restores its
 * length (up to the per-pass bound) and the stage turns that displacement into velocity. Soft: a spring of natural frequency f and damping ratio ζ on the rod's effective mass m,
 * solved implicitly (k = m·ω², c = 2·m·ζ·ω with ω = 2πf; γ = 1/(h·(c + h·k)), bias = C·h·k·γ), which
 * stays stable at any stiffness and needs no position pass.
 *
 * <p>Impulses ({@link #impulses()}): the impulse along the rod (soft: accumulated and warm-started;
 * rigid: this iteration's position corrections over h).
 */
final class DistanceJoint extends Joint {
    /** Below this distance (m) the rod has no direction: it pushes nothing that iteration. */
    private static final double MIN_LENGTH = 1e-12;

    private final DistanceJointDef def;
    private final double length;
    private double impulse;
    private double ux;
    private double uy;
    private double mass;
    private double gamma;
    private double bias;

    DistanceJoint(int id, DistanceJointDef def) {
        super(id, def, def.anchorA().x(), def.anchorA().y(), def.anchorB().x(), def.anchorB().y());
        this.def = def;
        this.length = Double.isNaN(def.length()) ? currentLength() : def.length();
    }

    private double currentLength() {
        double dx = worldAnchorBX() - worldAnchorAX();
        double dy = worldAnchorBY() - worldAnchorAY();
        return DMath.sqrt(dx * dx + dy * dy);
    }

    @Override
    public JointKind kind() {
        return JointKind.DISTANCE;
    }

    /** The distance the rod keeps. */
    public double length() {
        return length;
    }

    @Override
    public double[] impulses() {
        return new double[] {impulse};
    }

    @Override
    void setImpulses(double[] v) {
        impulse = v[0];
    }

    /** Direction A → B along the rod at the current arms into (ux, uy), and the current length. */
    private double direction() {
        double dx = bodyB.cx + rBx - bodyA.cx - rAx;
        double dy = bodyB.cy + rBy - bodyA.cy - rAy;
        double len = DMath.sqrt(dx * dx + dy * dy);
        if (len > MIN_LENGTH) {
            ux = dx / len;
            uy = dy / len;
        } else {
            ux = 0.0;
            uy = 0.0;
        }
        return len;
    }

    /** 1 / (mA + mB + iA·(rA × u)² + iB·(rB × u)²), 0 when nothing can move along u. */
    private double inverseEffectiveMass() {
        double crA = rAx * uy - rAy * ux;
        double crB = rBx * uy - rBy * ux;
        return mA + mB + iA * crA * crA + iB * crB * crB;
    }

    @Override
    void prepareConstraint(double h) {
        double len = direction();
        double inverse = inverseEffectiveMass();
        double m = inverse > 0.0 ? 1.0 / inverse : 0.0;
        gamma = 0.0;
        bias = 0.0;
        if (!def.rigid() && m > 0.0) {
            double omega = 2.0 * Math.PI * def.frequency();
            double k = m * omega * omega;
            double c = 2.0 * m * def.dampingRatio() * omega;
            double g = h * (c + h * k);
            gamma = g != 0.0 ? 1.0 / g : 0.0;
            bias = (len - length) * h * k * gamma;
            inverse += gamma;
        }
        mass = inverse > 0.0 ? 1.0 / inverse : 0.0;
    }

    @Override
    void warmStart(double ratio) {
        if (def.rigid()) {
            impulse = 0.0;
            return;
        }
        impulse *= ratio;
        applyImpulse(impulse * ux, impulse * uy, 0.0);
    }

    /** The soft rod's spring and damper; a rigid rod is held by the position pass alone. */
    @Override
    void solveVelocity(double h) {
        if (def.rigid()) {
            return;
        }
        double cdot = relativeVelocityX() * ux + relativeVelocityY() * uy;
        double delta = -mass * (cdot + bias + gamma * impulse);
        impulse += delta;
        applyImpulse(delta * ux, delta * uy, 0.0);
    }

    @Override
    void solvePosition(double h) {
        if (!def.rigid()) {
            return;
        }
        computeArms();
        double len = direction();
        // push along the rod as it was at the start of the iteration (SHAKE), measured along it now
        double ex = earlierBx + qBx - earlierAx - qAx;
        double ey = earlierBy + qBy - earlierAy - qAy;
        double el = DMath.sqrt(ex * ex + ey * ey);
        if (!(el > MIN_LENGTH)) {
            return;
        }
        ex /= el;
        ey /= el;
        double crA = rAx * uy - rAy * ux;
        double crB = rBx * uy - rBy * ux;
        double qrA = qAx * ey - qAy * ex;
        double qrB = qBx * ey - qBy * ex;
        double inverse = (mA + mB) * (ux * ex + uy * ey) + iA * crA * qrA + iB * crB * qrB;
        if (!(inverse > 0.0)) {
            return;
        }
        double c = VelocityPasses.clampSymmetric(len - length, MAX_LINEAR_CORRECTION);
        double lambda = -c / inverse;
        applyCorrection(lambda * ex, lambda * ey, 0.0);
        impulse += lambda / h;
    }
}
