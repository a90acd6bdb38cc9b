package crappy.dynamics;

import static crappy.dynamics.SoftConstraints.APPROACH;
import static crappy.dynamics.SoftConstraints.MAX_NORMAL_IMPULSE;
import static crappy.dynamics.SoftConstraints.NORMAL_IMPULSE;
import static crappy.dynamics.SoftConstraints.NORMAL_MASS;
import static crappy.dynamics.SoftConstraints.TANGENT_IMPULSE;
import static crappy.dynamics.SoftConstraints.TANGENT_MASS;

/**
 * The soft step's contact springs for one sub-step length, and one point's impulse update under
 * them: what {@link SoftStepPasses} and {@link PairedSoftPasses} both solve a point with, so the
 * two give the same bits. The normal impulse is λ = −m·(σ·vₙ + max(σ·β·s, −pushOut)) − ι·λ_acc
 * on a penetrating point in a biased pass (see {@link SoftStepPasses}), a speculative target s/h
 * on a point still apart, and rigid without bias in a relax pass.
 */
final class ContactSprings {
    /** The contact spring is kept below this fraction of the sub-step rate: a stiffer one cannot be resolved by it. */
    private static final double MAX_HERTZ_PER_SUBSTEP_RATE = 0.125;

    private double contactBiasRate;
    private double contactMassScale;
    private double contactImpulseScale;
    private double staticBiasRate;
    private double staticMassScale;
    private double staticImpulseScale;
    private double inverseH;
    private double pushOut;

    /**
     * The springs for sub-steps of {@code h}: {@code soft}'s frequency, capped at an eighth of the
     * sub-step rate, for contacts between two movable bodies; twice that against a body the solver
     * cannot move, so a stack resting on the ground is held stiffer at its base.
     */
    void prepare(SoftStep soft, double h) {
        double hertz = Math.min(soft.contactHertz(), MAX_HERTZ_PER_SUBSTEP_RATE / h);
        double zeta = soft.dampingRatio();
        double omega = 2.0 * Math.PI * hertz;
        double a1 = 2.0 * zeta + h * omega;
        double a2 = h * omega * a1;
        double a3 = 1.0 / (1.0 + a2);
        contactBiasRate = omega / a1;
        contactMassScale = a2 * a3;
        contactImpulseScale = a3;
        double omegaStatic = 2.0 * omega;
        double b1 = 2.0 * zeta + h * omegaStatic;
        double b2 = h * omegaStatic * b1;
        double b3 = 1.0 / (1.0 + b2);
        staticBiasRate = omegaStatic / b1;
        staticMassScale = b2 * b3;
        staticImpulseScale = b3;
        inverseH = 1.0 / h;
        pushOut = soft.pushOutSpeed();
    }

    /**
     * Solves the normal impulse of the point at {@code p} of {@code d}, at current separation
     * {@code s} and normal velocity {@code vn}, with the stiffer spring if {@code stiff}; keeps its
     * fastest approach if {@code track}. Writes its accumulated and largest impulse; returns the
     * change of its accumulated impulse.
     */
    double normalDelta(double[] d, int p, double s, double vn, boolean stiff, boolean useBias, boolean track) {
        double bias = 0.0;
        double scale = 1.0;
        double keep = 0.0;
        if (s > 0.0) {
            bias = s * inverseH;
        } else if (useBias) {
            double push = (stiff ? staticMassScale : contactMassScale) * (stiff ? staticBiasRate : contactBiasRate) * s;
            bias = push < -pushOut ? -pushOut : push;
            scale = stiff ? staticMassScale : contactMassScale;
            keep = stiff ? staticImpulseScale : contactImpulseScale;
        }
        double old = d[p + NORMAL_IMPULSE];
        double mass = d[p + NORMAL_MASS];
        // λ_acc − m·(σ·vₙ + bias) − ι·λ_acc with everything but vₙ summed first: only the last
        // multiply and subtract wait for the velocities the previous point changed
        double rest = (old - keep * old) - mass * bias;
        double gain = mass * scale;
        if (track && vn < d[p + APPROACH]) {
            d[p + APPROACH] = vn;
        }
        double trial = rest - gain * vn;
        double updated = trial <= 0.0 ? 0.0 : trial;
        d[p + NORMAL_IMPULSE] = updated;
        double most = d[p + MAX_NORMAL_IMPULSE];
        d[p + MAX_NORMAL_IMPULSE] = updated > most ? updated : most;
        return updated - old;
    }

    /**
     * Solves the friction impulse of the point at {@code p} of {@code d} at tangent velocity
     * {@code vt}, its accumulated impulse clamped to ±{@code friction} times its normal impulse.
     * Writes its accumulated impulse; returns its change.
     */
    static double tangentDelta(double[] d, int p, double vt, double friction) {
        double old = d[p + TANGENT_IMPULSE];
        double updated = VelocityPasses.clampSymmetric(old - d[p + TANGENT_MASS] * vt, friction * d[p + NORMAL_IMPULSE]);
        d[p + TANGENT_IMPULSE] = updated;
        return updated - old;
    }
}
