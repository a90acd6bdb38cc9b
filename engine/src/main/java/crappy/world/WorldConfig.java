package crappy.world;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.math.Vec2;

/**
 * The parameters of an update, per world with static defaults (the {@code DEFAULT_*} constants), and overridable per
 * update call. One update simulates {@code deltaT} seconds in {@code iterations} iterations (each
 * followed by collision handling) of {@code substeps} integrator sub-steps, so one sub-step is
 * h = deltaT / (iterations · substeps).
 *
 * @param gravity acceleration applied to every dynamic body (m/s²)
 * @param deltaT simulated seconds per update, > 0
 * @param iterations iterations per update, >= 1
 * @param substeps integrator sub-steps per iteration, >= 1
 * @param integrator how a sub-step advances the bodies
 * @param contacts the contact solver's passes per iteration and impulse timing
 * @param sleep whether and when still bodies stop being simulated
 */
public record WorldConfig(Vec2 gravity, double deltaT, int iterations, int substeps, Integrator integrator,
        ContactSettings contacts, SleepSettings sleep) {
    public static final Vec2 DEFAULT_GRAVITY = new Vec2(0.0, -9.81);
    public static final double DEFAULT_DELTA_T = 0.02;
    public static final int DEFAULT_ITERATIONS = 100;
    public static final int DEFAULT_SUBSTEPS = 2;
    public static final Integrator DEFAULT_INTEGRATOR = Integrator.SEMI_IMPLICIT_EULER;
    /** 20 ms per update, 100 iterations, 2 sub-steps, gravity (0, -9.81), semi-implicit Euler. */
    public static final WorldConfig DEFAULT = new WorldConfig(DEFAULT_GRAVITY, DEFAULT_DELTA_T, DEFAULT_ITERATIONS,
            DEFAULT_SUBSTEPS, DEFAULT_INTEGRATOR);

    /** A configuration with the default contact settings ({@link ContactSettings#DEFAULT}) and no sleeping. */
    public WorldConfig(Vec2 gravity, double deltaT, int iterations, int substeps, Integrator integrator) {
        this(gravity, deltaT, iterations, substeps, integrator, ContactSettings.DEFAULT);
    }

    /** A configuration with no sleeping ({@link SleepSettings#OFF}). */
    public WorldConfig(Vec2 gravity, double deltaT, int iterations, int substeps, Integrator integrator,
            ContactSettings contacts) {
        this(gravity, deltaT, iterations, substeps, integrator, contacts, SleepSettings.OFF);
    }

    public WorldConfig {
        if (gravity == null || !gravity.isFinite()) {
            throw new IllegalArgumentException("world gravity must be finite but was " + gravity);
        }
        if (!(deltaT > 0.0) || !Double.isFinite(deltaT)) {
            throw new IllegalArgumentException("world deltaT must be > 0 and finite but was " + deltaT);
        }
        if (iterations < 1) {
            throw new IllegalArgumentException("world iterations must be >= 1 but was " + iterations);
        }
        if (substeps < 1) {
            throw new IllegalArgumentException("world substeps must be >= 1 but was " + substeps);
        }
        if ((long) iterations * substeps > Integer.MAX_VALUE) {
            throw new IllegalArgumentException("world iterations × substeps must fit an int but was "
                    + iterations + " × " + substeps);
        }
        if (integrator == null) {
            throw new IllegalArgumentException("world integrator must not be null");
        }
        if (contacts == null) {
            throw new IllegalArgumentException("world contacts must not be null");
        }
        if (sleep == null) {
            throw new IllegalArgumentException("world sleep must not be null");
        }
    }

    /** The engine defaults with the solver knobs of the named {@link Preset} ({@code fast}, {@code default}, {@code accurate}). */
    public static WorldConfig preset(String name) {
        return Preset.named(name).config();
    }

    /** This configuration with the solver knobs of {@code preset}; gravity and deltaT kept. */
    public WorldConfig withPreset(Preset preset) {
        return preset.applyTo(this);
    }

    /** Simulated seconds per iteration: deltaT / iterations. */
    public double iterationDeltaT() {
        return deltaT / iterations;
    }

    /** Simulated seconds per sub-step: deltaT / (iterations · substeps), one division. */
    public double substepDeltaT() {
        return deltaT / ((double) iterations * substeps);
    }

    public WorldConfig withGravity(double gx, double gy) {
        return new WorldConfig(new Vec2(gx, gy), deltaT, iterations, substeps, integrator, contacts, sleep);
    }

    public WorldConfig withDeltaT(double newDeltaT) {
        return new WorldConfig(gravity, newDeltaT, iterations, substeps, integrator, contacts, sleep);
    }

    public WorldConfig withIterations(int newIterations) {
        return new WorldConfig(gravity, deltaT, newIterations, substeps, integrator, contacts, sleep);
    }

    public WorldConfig withSubsteps(int newSubsteps) {
        return new WorldConfig(gravity, deltaT, iterations, newSubsteps, integrator, contacts, sleep);
    }

    public WorldConfig withSleep(SleepSettings newSleep) {
        return new WorldConfig(gravity, deltaT, iterations, substeps, integrator, contacts, newSleep);
    }

    public WorldConfig withContacts(ContactSettings newContacts) {
        return new WorldConfig(gravity, deltaT, iterations, substeps, integrator, newContacts, sleep);
    }

    /** The fraction of a constant acceleration's H² this configuration's integrator turns into displacement per iteration. */
    public double constantAccelerationFraction() {
        return integrator.constantAccelerationFraction(substeps);
    }

    public WorldConfig withIntegrator(Integrator newIntegrator) {
        return new WorldConfig(gravity, deltaT, iterations, substeps, newIntegrator, contacts, sleep);
    }
}
