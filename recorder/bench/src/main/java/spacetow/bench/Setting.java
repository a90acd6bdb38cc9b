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
     * The setting {@link #label} spells (without {@code +sleep}, and sleeping off), e.g.
     * {@code sie/1/1/4/1/this}; anything else is rejected naming the part that is wrong and what it
     * must be.
     */
    static Setting parse(String label) {
        String[] f = label.strip().split("/", -1);
        if (f.length != 6) {
            throw new IllegalArgumentException("setting must be integrator/iterations/substeps/velocity passes/"
                    + "position passes/timing, e.g. sie/1/1/4/1/this, but was '" + label + "'");
        }
        Integrator integrator = switch (f[0]) {
            case "sie" -> Integrator.SEMI_IMPLICIT_EULER;
            case "heun" -> Integrator.IMPROVED_EULER;
            case "rk4" -> Integrator.RK4;
            default -> throw new IllegalArgumentException("setting '" + label + "': integrator must be sie, heun or rk4 but was '"
                    + f[0] + "'");
        };
        ImpulseTiming timing = switch (f[5]) {
            case "this" -> ImpulseTiming.THIS_ITERATION;
            case "next" -> ImpulseTiming.NEXT_ITERATION;
            default -> throw new IllegalArgumentException("setting '" + label + "': timing must be this or next but was '"
                    + f[5] + "'");
        };
        ContactSettings contacts = new ContactSettings(count(label, "velocity passes", f[3], 1),
                count(label, "position passes", f[4], 0), timing);
        return new Setting(integrator, count(label, "iterations", f[1], 1), count(label, "substeps", f[2], 1), contacts);
    }

    private static int count(String label, String what, String text, int least) {
        int n;
        try {
            n = Integer.parseInt(text);
        } catch (NumberFormatException e) {
            n = Integer.MIN_VALUE;
        }
        if (n < least || n > 10_000) {
            throw new IllegalArgumentException("setting '" + label + "': " + what + " must be an integer from " + least
                    + " to 10000 but was '" + text + "'");
        }
        return n;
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
