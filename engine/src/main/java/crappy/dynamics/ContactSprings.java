package crappy.dynamics;

import static crappy.dynamics.SoftConstraints.APPROACH;
import static crappy.dynamics.SoftConstraints.MAX_NORMAL_IMPULSE;
import static crappy.dynamics.SoftConstraints.NORMAL_IMPULSE;
import static crappy.dynamics.SoftConstraints.NORMAL_MASS;
import static crappy.dynamics.SoftConstraints.SPRING_KEEP;
import static crappy.dynamics.SoftConstraints.SPRING_MASS_SCALE;
import static crappy.dynamics.SoftConstraints.SPRING_PUSH_RATE;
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
     * Writes a constraint's spring into its header at {@code base} of {@code d}: the stiffer one if
     * {@code stiff}. The push rate σ·β is the product the biased update multiplies the separation
     * by, formed once here instead of per point and pass (the same product, so the same bits).
     */
    void write(double[] d, int base, boolean stiff) {
        d[base + SPRING_PUSH_RATE] = stiff ? staticMassScale * staticBiasRate : contactMassScale * contactBiasRate;
        d[base + SPRING_MASS_SCALE] = stiff ? staticMassScale : contactMassScale;
        d[base + SPRING_KEEP] = stiff ? staticImpulseScale : contactImpulseScale;
    }

    /**
     * A biased pass: solves the normal impulse of the point at {@code p} of {@code d}, at current
     * separation {@code s} and normal velocity {@code vn}, with the spring in the header at
     * {@code base} ({@link #write}); keeps its fastest approach if {@code track}. Writes its
     * accumulated and largest impulse; returns the change of its accumulated impulse.
     */
    double biasedDelta(double[] d, int base, int p, double s, double vn, boolean track) {
        double old = d[p + NORMAL_IMPULSE];
        double mass = d[p + NORMAL_MASS];
        double rest;
        double gain;
        if (s > 0.0) {
            // speculative, no spring: scale 1 and keep 0, whose terms are exact no-ops
            rest = old - mass * (s * inverseH);
            gain = mass;
        } else {
            double push = d[base + SPRING_PUSH_RATE] * s;
            double bias = push < -pushOut ? -pushOut : push;
            double keep = d[base + SPRING_KEEP];
            // λ_acc − m·(σ·vₙ + bias) − ι·λ_acc with everything but vₙ summed first: only the last
            // multiply and subtract wait for the velocities the previous point changed
            rest = (old - keep * old) - mass * bias;
            gain = mass * d[base + SPRING_MASS_SCALE];
        }
        if (track && vn < d[p + APPROACH]) {
            d[p + APPROACH] = vn;
        }
        return settle(d, p, old, rest - gain * vn);
    }

    /**
     * A relax pass: solves the normal impulse of the point at {@code p} of {@code d} without bias,
     * rigid when penetrating, speculative (closing at up to s/h) when apart. Writes its accumulated
     * and largest impulse; returns the change of its accumulated impulse.
     */
    double relaxedDelta(double[] d, int p, double s, double vn) {
        double old = d[p + NORMAL_IMPULSE];
        double mass = d[p + NORMAL_MASS];
        double rest = s > 0.0 ? old - mass * (s * inverseH) : old;
        return settle(d, p, old, rest - mass * vn);
    }

    /** The accumulated impulse at {@code p} becomes {@code trial} clamped at 0, its largest kept; returns the change. */
    private static double settle(double[] d, int p, double old, double trial) {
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
