package crappy.dynamics;

/**
 * Body sleeping: whether groups of dynamic bodies that have stayed nearly still for a while stop
 * being simulated until something disturbs them, and what counts as still. Off by default, so
 * worlds that do not ask for it keep their state hashes. The default tolerances, 0.05 m/s (Box2D's
 * sleep threshold) and 10°/s, were chosen from a sweep of the standard scenes (docs/collision.md,
 * "Choosing the tolerance"): the pyramid then sleeps at update 95 instead of 242, with its top box
 * 0.034 m from its start instead of 0.024.
 *
 * <p>A body is still while |v| ≤ {@code linearTolerance} and |ω| ≤ {@code angularTolerance} at the
 * end of an update; its still time then grows by the update's deltaT (simulated time only), and
 * any faster motion resets it to 0. Bodies joined by a contact or a connector form an island; an
 * island whose every body has been still for {@code timeToSleep} falls asleep at once: velocities
 * set to 0, no integration, no narrow phase against statics or other sleepers, no contact solve,
 * no callbacks. What wakes a body is listed in docs/collision.md ("Sleeping").
 *
 * @param enabled whether bodies may fall asleep at all
 * @param linearTolerance largest speed of the centre of mass that counts as still (m/s), >= 0
 * @param angularTolerance largest angular speed that counts as still (rad/s), >= 0
 * @param timeToSleep how long an island must be still before it sleeps (s), > 0
 */
public record SleepSettings(boolean enabled, double linearTolerance, double angularTolerance, double timeToSleep) {
    public static final double DEFAULT_LINEAR_TOLERANCE = 0.05;
    /** Ten degrees per second, in radians per second (π/18). */
    public static final double DEFAULT_ANGULAR_TOLERANCE = Math.PI / 18.0;
    public static final double DEFAULT_TIME_TO_SLEEP = 0.5;
    /** Sleeping off (the engine default). */
    public static final SleepSettings OFF =
            new SleepSettings(false, DEFAULT_LINEAR_TOLERANCE, DEFAULT_ANGULAR_TOLERANCE, DEFAULT_TIME_TO_SLEEP);
    /** Sleeping on with the default tolerances: 0.05 m/s, 10°/s, 0.5 s. */
    public static final SleepSettings ON =
            new SleepSettings(true, DEFAULT_LINEAR_TOLERANCE, DEFAULT_ANGULAR_TOLERANCE, DEFAULT_TIME_TO_SLEEP);

    public SleepSettings {
        if (!(linearTolerance >= 0.0) || !Double.isFinite(linearTolerance)) {
            throw new IllegalArgumentException("sleep linearTolerance must be >= 0 and finite but was " + linearTolerance);
        }
        if (!(angularTolerance >= 0.0) || !Double.isFinite(angularTolerance)) {
            throw new IllegalArgumentException("sleep angularTolerance must be >= 0 and finite but was " + angularTolerance);
        }
        if (!(timeToSleep > 0.0) || !Double.isFinite(timeToSleep)) {
            throw new IllegalArgumentException("sleep timeToSleep must be > 0 and finite but was " + timeToSleep);
        }
    }

    /** True for {@link #OFF}: nothing about sleeping needs recording. */
    public boolean isDefault() {
        return equals(OFF);
    }

    /** These settings with {@code on} as the switch. */
    public SleepSettings withEnabled(boolean on) {
        return new SleepSettings(on, linearTolerance, angularTolerance, timeToSleep);
    }

    /** Whether a body moving at (vx, vy, ω) counts as still. */
    boolean still(double vx, double vy, double w) {
        return vx * vx + vy * vy <= linearTolerance * linearTolerance && Math.abs(w) <= angularTolerance;
    }
}
