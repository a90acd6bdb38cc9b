package crappy.dynamics;

/**
 * The soft-step contact mode and its constants. Off (the default), an iteration integrates its
 * sub-steps first and then solves the contacts it finds once ({@link ContactSolver}). On, an
 * iteration finds its contacts once, at its start, and then makes its sub-steps inside the
 * contact solve: each integrates velocities, warm-starts, makes the biased velocity passes,
 * integrates positions and, with {@code relax}, makes one pass without bias; restitution and the
 * warm-start store follow the last sub-step (docs/step-pipeline.md, "Soft step").
 *
 * <p>Why soft: the biased pass pushes a penetrating point apart as a damped spring of natural
 * frequency {@code contactHertz} and damping ratio {@code dampingRatio} would, measured on the
 * point's current separation, estimated from both bodies' motion since the contacts were found;
 * the spring's push is capped at {@code pushOutSpeed}. A spring slower than the sub-step rate
 * cannot overshoot, so deep overlaps come out smoothly without position passes, and the relax
 * pass takes the push's velocity back out so it adds no bounce.
 *
 * @param enabled whether iterations use the soft step
 * @param contactHertz the contact spring's natural frequency (Hz), > 0 and finite; capped at an
 *        eighth of the sub-step rate, and doubled for a contact with a body the solver cannot move
 * @param dampingRatio the spring's damping ratio, >= 0 and finite (10: heavily over-damped)
 * @param pushOutSpeed the fastest a penetrating point is pushed apart (m/s), > 0 and finite
 * @param relax whether each sub-step ends with a velocity pass without bias
 */
public record SoftStep(boolean enabled, double contactHertz, double dampingRatio, double pushOutSpeed,
        boolean relax) {
    public static final double DEFAULT_CONTACT_HERTZ = 30.0;
    public static final double DEFAULT_DAMPING_RATIO = 10.0;
    public static final double DEFAULT_PUSH_OUT_SPEED = 3.0;
    /** Off, with the constants a world gets when it turns it on without naming others. */
    public static final SoftStep OFF = new SoftStep(false, DEFAULT_CONTACT_HERTZ, DEFAULT_DAMPING_RATIO,
            DEFAULT_PUSH_OUT_SPEED, true);
    /** On with the default constants: 30 Hz, damping ratio 10, 3 m/s, relax pass on. */
    public static final SoftStep ON = OFF.withEnabled(true);

    public SoftStep {
        if (!(contactHertz > 0.0) || !Double.isFinite(contactHertz)) {
            throw new IllegalArgumentException("soft step contactHertz must be > 0 and finite but was " + contactHertz);
        }
        if (!(dampingRatio >= 0.0) || !Double.isFinite(dampingRatio)) {
            throw new IllegalArgumentException("soft step dampingRatio must be >= 0 and finite but was " + dampingRatio);
        }
        if (!(pushOutSpeed > 0.0) || !Double.isFinite(pushOutSpeed)) {
            throw new IllegalArgumentException("soft step pushOutSpeed must be > 0 and finite but was " + pushOutSpeed);
        }
    }

    public SoftStep withEnabled(boolean on) {
        return new SoftStep(on, contactHertz, dampingRatio, pushOutSpeed, relax);
    }

    public SoftStep withContactHertz(double hertz) {
        return new SoftStep(enabled, hertz, dampingRatio, pushOutSpeed, relax);
    }

    public SoftStep withDampingRatio(double ratio) {
        return new SoftStep(enabled, contactHertz, ratio, pushOutSpeed, relax);
    }

    public SoftStep withPushOutSpeed(double speed) {
        return new SoftStep(enabled, contactHertz, dampingRatio, speed, relax);
    }

    public SoftStep withRelax(boolean on) {
        return new SoftStep(enabled, contactHertz, dampingRatio, pushOutSpeed, on);
    }

    /** The constants are the defaults (on or off). */
    public boolean hasDefaultConstants() {
        return withEnabled(false).equals(OFF);
    }
}
