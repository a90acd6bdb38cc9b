package spacetow.bench;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.world.Preset;
import crappy.world.WorldConfig;
import java.util.Locale;

/**
 * One point of the study's grid: the solver knobs a world runs with — integrator, iterations per
 * update, sub-steps per iteration, the contact solver's settings and body sleeping; gravity and
 * deltaT stay the scene's.
 */
record Setting(Integrator integrator, int iterations, int substeps, ContactSettings contacts, SleepSettings sleep) {
    /** A setting with the engine's default contact settings (4 velocity, 2 position passes, next-iteration impulses). */
    Setting(Integrator integrator, int iterations, int substeps) {
        this(integrator, iterations, substeps, ContactSettings.DEFAULT);
    }

    /** A setting without sleeping. */
    Setting(Integrator integrator, int iterations, int substeps, ContactSettings contacts) {
        this(integrator, iterations, substeps, contacts, SleepSettings.OFF);
    }

    /** This setting with {@code newSleep}. */
    Setting withSleep(SleepSettings newSleep) {
        return new Setting(integrator, iterations, substeps, contacts, newSleep);
    }

    static Setting of(Preset preset) {
        return new Setting(preset.integrator(), preset.iterations(), preset.substeps(), preset.contacts());
    }

    WorldConfig applyTo(WorldConfig base) {
        return new WorldConfig(base.gravity(), base.deltaT(), iterations, substeps, integrator, contacts, sleep);
    }

    /**
     * Eight times the iterations and the sub-steps, same integrator and contact settings: the
     * high-resolution reference for levels. A level's own setting has the default contact settings
     * (level files cannot name others), so its reference is the same run whatever the compared point's contacts.
     */
    Setting refined() {
        return new Setting(integrator, 8 * iterations, 8 * substeps, contacts, sleep);
    }

    /** Short name of the integrator for tables: {@code sie}, {@code heun}, {@code rk4}. */
    String integratorLabel() {
        return switch (integrator) {
            case SEMI_IMPLICIT_EULER -> "sie";
            case IMPROVED_EULER -> "heun";
            case RK4 -> "rk4";
        };
    }

    /** Short name of the impulse timing for tables: {@code next} or {@code this} (iteration). */
    String timingLabel() {
        return timingLabel(contacts.timing());
    }

    static String timingLabel(ImpulseTiming timing) {
        return switch (timing) {
            case NEXT_ITERATION -> "next";
            case THIS_ITERATION -> "this";
        };
    }

    /**
     * integrator/iterations/sub-steps/velocity passes/position passes/timing, e.g.
     * {@code rk4/1/1/8/3/this}, with {@code +sleep} when sleeping is on.
     */
    String label() {
        return String.format(Locale.ROOT, "%s/%d/%d/%d/%d/%s%s", integratorLabel(), iterations, substeps,
                contacts.velocityPasses(), contacts.positionPasses(), timingLabel(), sleep.enabled() ? "+sleep" : "");
    }
}
