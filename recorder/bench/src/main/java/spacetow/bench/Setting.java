package spacetow.bench;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.dynamics.SoftStep;
import crappy.world.Preset;
import crappy.world.WorldConfig;
import java.util.Locale;

/**
 * One point of the study's grid: the solver knobs a world runs with — integrator, iterations per
 * update, sub-steps per iteration, the contact solver's settings and body sleeping; gravity and
 * deltaT stay the scene's.
 */
record Setting(Integrator integrator, int iterations, int substeps, ContactSettings contacts, SleepSettings sleep) {
    private static final String SOFT = "soft";
    private static final String RELAX = "relax";
    private static final String NO_RELAX = "norelax";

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

    /**
     * Short name of the integrator for tables: {@code sie}, {@code heun}, {@code rk4}, or
     * {@code soft} for the soft step (whose sub-steps are semi-implicit Euler's, inside the contact solve).
     */
    String integratorLabel() {
        if (contacts.soft()) {
            return SOFT;
        }
        return switch (integrator) {
            case SEMI_IMPLICIT_EULER -> "sie";
            case IMPROVED_EULER -> "heun";
            case RK4 -> "rk4";
        };
    }

    /**
     * Short name of the impulse timing for tables: {@code next} or {@code this} (iteration); for
     * the soft step, which has no timing, {@code relax} or {@code norelax}.
     */
    String timingLabel() {
        if (contacts.soft()) {
            return contacts.softStep().relax() ? RELAX : NO_RELAX;
        }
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
     * {@code sie/1/1/4/1/this} or, for the soft step, {@code soft/1/4/1/3/relax} (its velocity
     * passes are per sub-step; the position passes serve the joints); anything else is rejected
     * naming the part that is wrong and what it must be.
     */
    static Setting parse(String label) {
        String[] f = label.strip().split("/", -1);
        if (f.length != 6) {
            throw new IllegalArgumentException("setting must be integrator/iterations/substeps/velocity passes/"
                    + "position passes/timing, e.g. sie/1/1/4/1/this or soft/1/4/1/3/relax, but was '" + label + "'");
        }
        boolean soft = f[0].equals(SOFT);
        Integrator integrator = switch (f[0]) {
            case "sie", SOFT -> Integrator.SEMI_IMPLICIT_EULER;
            case "heun" -> Integrator.IMPROVED_EULER;
            case "rk4" -> Integrator.RK4;
            default -> throw new IllegalArgumentException("setting '" + label
                    + "': integrator must be sie, heun, rk4 or soft but was '" + f[0] + "'");
        };
        ContactSettings contacts = new ContactSettings(count(label, "velocity passes", f[3], 1),
                count(label, "position passes", f[4], 0), ContactSettings.DEFAULT.timing());
        contacts = soft ? contacts.withSoftStep(SoftStep.ON.withRelax(relax(label, f[5])))
                : contacts.withTiming(timing(label, f[5]));
        return new Setting(integrator, count(label, "iterations", f[1], 1), count(label, "substeps", f[2], 1), contacts);
    }

    private static ImpulseTiming timing(String label, String text) {
        return switch (text) {
            case "this" -> ImpulseTiming.THIS_ITERATION;
            case "next" -> ImpulseTiming.NEXT_ITERATION;
            default -> throw new IllegalArgumentException("setting '" + label + "': timing must be this or next but was '"
                    + text + "'");
        };
    }

    private static boolean relax(String label, String text) {
        return switch (text) {
            case RELAX -> true;
            case NO_RELAX -> false;
            default -> throw new IllegalArgumentException("setting '" + label + "': a soft setting ends in relax or "
                    + NO_RELAX + " but was '" + text + "'");
        };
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
