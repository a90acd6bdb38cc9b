package spacetow.level;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.dynamics.SoftStep;
import java.util.function.Consumer;
import spacetow.input.Echo;

/**
 * Reads a file's {@code world} ({@code docs/scene-format.md#world}): gravity, time step, iterations
 * and sub-steps, integrator, contact and sleep settings, each within the engine's bounds; an
 * absent value takes the engine's default, so that a file means the same as the equivalent code.
 */
final class WorldReader {
    /** Most contact passes a file may ask for; like the bound on sub-steps, more is a typo, not a setting. */
    static final int MAX_PASSES = 1000;

    private final Consumer<OldSpelling> oldSpellings;

    /** A reader that tells {@code oldSpellings} of every value spelt as it used to be. */
    WorldReader(Consumer<OldSpelling> oldSpellings) {
        this.oldSpellings = oldSpellings;
    }

    WorldDef world(Fields f) {
        WorldDef world = new WorldDef(
                f.vec("gravity", WorldDef.DEFAULT_GRAVITY),
                f.number("deltaT", WorldDef.DEFAULT_DELTA_T, Bound.between(1e-6, 1.0, "from 0.000001 to 1")),
                f.integer("iterations", WorldDef.DEFAULT_ITERATIONS, 1, 100_000),
                f.integer("substeps", WorldDef.DEFAULT_SUBSTEPS, 1, 1000),
                f.string("integrator", null),
                f.has("contacts") ? contacts(f.object("contacts")) : ContactSettings.DEFAULT,
                f.has("sleep") ? sleep(f.object("sleep")) : SleepSettings.OFF);
        if (world.integrator() != null) {
            Integrator integrator = EngineDefs.integrator(world.integrator());
            if (integrator == null) {
                throw f.fail("integrator", f.pathOf("integrator") + " must be one of " + EngineDefs.integratorNames()
                        + " but was " + Echo.quote(world.integrator()));
            }
            noteOldSpelling(f, "integrator", integrator);
        }
        f.finish();
        return world;
    }

    /** The world's contact settings; each absent field takes its value from {@link ContactSettings#DEFAULT}. */
    private ContactSettings contacts(Fields f) {
        int velocityPasses = f.integer("velocityPasses", ContactSettings.DEFAULT_VELOCITY_PASSES, 1, MAX_PASSES);
        int positionPasses = f.integer("positionPasses", ContactSettings.DEFAULT_POSITION_PASSES, 0, MAX_PASSES);
        String timingName = f.string("impulseTiming", EngineDefs.timingName(ContactSettings.DEFAULT.timing()));
        ImpulseTiming timing = EngineDefs.timing(timingName);
        if (timing == null) {
            throw f.fail("impulseTiming", f.pathOf("impulseTiming") + " must be one of " + EngineDefs.timingNames()
                    + " but was " + Echo.quote(timingName));
        }
        if (f.has("impulseTiming")) {
            noteOldSpelling(f, "impulseTiming", timing);
        }
        SoftStep soft = softStep(f);
        f.finish();
        return new ContactSettings(velocityPasses, positionPasses, timing, soft);
    }

    /**
     * The soft step's switch and constants ({@code softStep}, {@code contactHertz},
     * {@code contactDampingRatio}, {@code pushOutSpeed}, {@code relax}), each absent one the engine's
     * default ({@link SoftStep#OFF}); the bounds are the engine's.
     */
    private static SoftStep softStep(Fields f) {
        return new SoftStep(f.bool("softStep", SoftStep.OFF.enabled()),
                f.number("contactHertz", SoftStep.DEFAULT_CONTACT_HERTZ, Bound.positive()),
                f.number("contactDampingRatio", SoftStep.DEFAULT_DAMPING_RATIO, Bound.nonNegative()),
                f.number("pushOutSpeed", SoftStep.DEFAULT_PUSH_OUT_SPEED, Bound.positive()),
                f.bool("relax", SoftStep.OFF.relax()));
    }

    /**
     * The world's sleep settings. Giving the object asks for sleeping, so {@code enabled} defaults
     * to true here (an absent object is {@link SleepSettings#OFF}); each absent tolerance takes the
     * engine default. The bounds are the engine's ({@link SleepSettings}).
     */
    private SleepSettings sleep(Fields f) {
        boolean enabled = f.bool("enabled", true);
        double linear = f.number("linearTolerance", SleepSettings.DEFAULT_LINEAR_TOLERANCE, Bound.nonNegative());
        double angular = f.number("angularTolerance", SleepSettings.DEFAULT_ANGULAR_TOLERANCE, Bound.nonNegative());
        double time = f.number("timeToSleep", SleepSettings.DEFAULT_TIME_TO_SLEEP, Bound.positive());
        f.finish();
        return new SleepSettings(enabled, linear, angular, time);
    }

    /** Tells of a value named in a spelling other than its kebab-case one (case aside, which is free). */
    private void noteOldSpelling(Fields f, String field, Enum<?> value) {
        String given = f.string(field, null);
        if (EnumNames.isOldSpelling(value, given)) {
            oldSpellings.accept(f.oldSpelling(field, EnumNames.kebab(value)));
        }
    }
}
