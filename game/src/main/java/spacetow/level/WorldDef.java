package spacetow.level;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.math.Vec2;
import crappy.world.Preset;
import crappy.world.WorldConfig;

/**
 * A world's configuration as a scene gives it. Unset fields take the engine's defaults (20 ms per
 * update, 100 iterations, 2 sub-steps, gravity (0, -9.81), {@link ContactSettings#DEFAULT},
 * {@link SleepSettings#OFF}); SpaceTow levels set gravity (0, -0.95).
 *
 * @param deltaT     simulated seconds per update
 * @param integrator integrator name, or null for the engine default
 * @param contacts   the contact solver's passes and impulse timing (the file's {@code contacts} object)
 * @param sleep      whether and when still bodies stop being simulated (the file's {@code sleep} object)
 */
public record WorldDef(Vec2 gravity, double deltaT, int iterations, int substeps, String integrator,
        ContactSettings contacts, SleepSettings sleep) {
    public static final Vec2 DEFAULT_GRAVITY = new Vec2(0.0, -9.81);
    public static final double DEFAULT_DELTA_T = 0.02;
    public static final int DEFAULT_ITERATIONS = 100;
    public static final int DEFAULT_SUBSTEPS = 2;

    public static final WorldDef DEFAULT =
            new WorldDef(DEFAULT_GRAVITY, DEFAULT_DELTA_T, DEFAULT_ITERATIONS, DEFAULT_SUBSTEPS, null);

    public WorldDef {
        if (contacts == null) {
            throw new IllegalArgumentException("world contacts must not be null");
        }
        if (sleep == null) {
            throw new IllegalArgumentException("world sleep must not be null");
        }
    }

    /** A configuration with the default contact settings and sleeping off. */
    public WorldDef(Vec2 gravity, double deltaT, int iterations, int substeps, String integrator) {
        this(gravity, deltaT, iterations, substeps, integrator, ContactSettings.DEFAULT, SleepSettings.OFF);
    }

    /** The scene-file form of an engine configuration, contact and sleep settings included. */
    public static WorldDef of(WorldConfig config) {
        return new WorldDef(config.gravity(), config.deltaT(), config.iterations(), config.substeps(),
                integratorName(config.integrator()), config.contacts(), config.sleep());
    }

    /** The name scene files give an integrator: SEMI_IMPLICIT_EULER is "semi-implicit-euler". */
    public static String integratorName(Integrator integrator) {
        return EngineDefs.integratorName(integrator);
    }

    /** The name scene files give an impulse timing: THIS_ITERATION is "this-iteration". */
    public static String timingName(ImpulseTiming timing) {
        return EngineDefs.timingName(timing);
    }

    /** This configuration with other solver knobs; gravity, deltaT, the contact and sleep settings kept. */
    public WorldDef withSolver(Integrator newIntegrator, int newIterations, int newSubsteps) {
        return new WorldDef(gravity, deltaT, newIterations, newSubsteps, EngineDefs.integratorName(newIntegrator),
                contacts, sleep);
    }

    /** This configuration with other contact settings; everything else kept. */
    public WorldDef withContacts(ContactSettings newContacts) {
        return new WorldDef(gravity, deltaT, iterations, substeps, integrator, newContacts, sleep);
    }

    /** This configuration with other sleep settings; everything else kept. */
    public WorldDef withSleep(SleepSettings newSleep) {
        return new WorldDef(gravity, deltaT, iterations, substeps, integrator, contacts, newSleep);
    }

    /**
     * This configuration with the solver knobs and contact settings of {@code preset}
     * ({@code --preset}); the sleep settings are the scene's, as {@link Preset#applyTo} keeps them.
     */
    public WorldDef withPreset(Preset preset) {
        return withSolver(preset.integrator(), preset.iterations(), preset.substeps()).withContacts(preset.contacts());
    }
}
