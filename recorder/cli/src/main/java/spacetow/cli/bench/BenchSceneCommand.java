package spacetow.cli.bench;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.SleepSettings;
import crappy.dynamics.SoftStep;
import crappy.world.Preset;
import crappy.world.WorldConfig;
import java.io.PrintWriter;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import spacetow.bench.SceneBenchmark;
import spacetow.cli.ExitCode;
import spacetow.cli.PresetNames;
import spacetow.cli.UserInputException;

/**
 * {@code spacetow bench scene rain|pyramid|cave}: one standard comparison scene at deltaT 1/60 s,
 * gravity (0, −10); prints {@code scene=<name> us_per_update=<median> hash=<hex> <quality>=<value>
 * bytes_per_update=<mean> steady_bytes_per_update=<mean>}, with {@code --sleep} followed by what an
 * update costs once every body sleeps.
 */
@Command(name = "scene", mixinStandardHelpOptions = true,
        description = "Run a standard engine-comparison scene and print: scene=<name> us_per_update=<median of 5 "
                + "after a warm-up> hash=<final state hash> <quality>=<value> bytes_per_update=<bytes allocated "
                + "per update, mean over the timed runs> steady_bytes_per_update=<the same over the second half of "
                + "each run>; with --sleep also asleep_at=<first update with every body asleep> all_asleep_us=<CPU "
                + "us of an update once all sleep> all_asleep_us_per_1000=<the same per 1000 sleeping bodies>.")
final class BenchSceneCommand implements Callable<Integer> {
    @Parameters(arity = "1..*", paramLabel = "SCENE", description = "rain, pyramid or cave (several allowed).")
    List<String> scenes;

    @Option(names = "--preset", paramLabel = PresetNames.LABELS, description = "Solver preset (default: ${DEFAULT-VALUE}).")
    String preset = "fast";

    @Option(names = "--setting", paramLabel = "SETTING", description = "Instead of --preset: the solver knobs spelt "
            + "integrator/iterations/substeps/velocity passes/position passes/timing, as the accuracy study labels its "
            + "points, e.g. sie/1/1/4/1/this or soft/1/4/1/3/relax.")
    String setting;

    @Option(names = "--contact-hertz", paramLabel = "HZ", description = "With a soft --setting: the contact spring's "
            + "natural frequency in Hz (> 0; capped at an eighth of the sub-step rate). Default: "
            + SoftStep.DEFAULT_CONTACT_HERTZ + ".")
    Double contactHertz;

    @Option(names = "--damping-ratio", paramLabel = "ZETA", description = "With a soft --setting: the contact spring's "
            + "damping ratio (>= 0). Default: " + SoftStep.DEFAULT_DAMPING_RATIO + ".")
    Double dampingRatio;

    @Option(names = "--sleep", description = "Let still bodies fall asleep (engine default tolerances: 0.05 m/s, "
            + "10 deg/s, 0.5 s), as the reference engines do by default. Off unless given.")
    boolean sleep;

    @Option(names = "--sleep-tolerance", paramLabel = "M_PER_S", description = "With sleeping on (implies --sleep): "
            + "the largest speed that counts as still, in m/s; the angular tolerance scales with it (2 deg/s per "
            + "0.01 m/s). Default: the engine's.")
    Double sleepTolerance;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        if (setting != null && spec.commandLine().getParseResult().hasMatchedOption("--preset")) {
            throw new UserInputException("--setting and --preset cannot both be given: --setting names every solver knob");
        }
        Preset chosen = PresetNames.named(spec, "--preset", preset);
        for (String scene : scenes) {
            if (!SceneBenchmark.names().contains(scene)) {
                throw new UserInputException("scene must be one of " + String.join(", ", SceneBenchmark.names())
                        + " but was " + scene);
            }
        }
        SleepSettings sleeping = sleepSettings();
        PrintWriter out = spec.commandLine().getOut();
        for (String scene : scenes) {
            out.println(SceneBenchmark.run(scene, config(chosen, sleeping)).line());
            out.flush();
        }
        return ExitCode.OK;
    }

    private WorldConfig config(Preset chosen, SleepSettings sleeping) {
        WorldConfig config;
        if (setting == null) {
            config = SceneBenchmark.config(chosen, sleeping);
        } else {
            try {
                config = SceneBenchmark.config(setting, sleeping);
            } catch (IllegalArgumentException e) {
                throw new UserInputException("--setting: " + e.getMessage(), e);
            }
        }
        return withSpring(config);
    }

    /** The soft step's spring as --contact-hertz and --damping-ratio ask, which only a soft setting has. */
    private WorldConfig withSpring(WorldConfig config) {
        if (contactHertz == null && dampingRatio == null) {
            return config;
        }
        String option = contactHertz != null ? "--contact-hertz" : "--damping-ratio";
        ContactSettings contacts = config.contacts();
        if (!contacts.soft()) {
            throw new UserInputException(option + " needs a soft --setting, e.g. soft/1/4/1/3/relax");
        }
        SoftStep soft = contacts.softStep();
        try {
            if (contactHertz != null) {
                soft = soft.withContactHertz(contactHertz);
            }
            if (dampingRatio != null) {
                soft = soft.withDampingRatio(dampingRatio);
            }
        } catch (IllegalArgumentException e) {
            throw new UserInputException(e.getMessage(), e);
        }
        return config.withContacts(contacts.withSoftStep(soft));
    }

    private SleepSettings sleepSettings() {
        if (sleepTolerance == null) {
            return sleep ? SleepSettings.ON : SleepSettings.OFF;
        }
        if (!(sleepTolerance > 0.0) || sleepTolerance.isInfinite()) {
            throw new UserInputException("--sleep-tolerance must be > 0 and finite but was " + sleepTolerance);
        }
        double perLinear = SleepSettings.DEFAULT_ANGULAR_TOLERANCE / SleepSettings.DEFAULT_LINEAR_TOLERANCE;
        return new SleepSettings(true, sleepTolerance, sleepTolerance * perLinear, SleepSettings.ON.timeToSleep());
    }
}
