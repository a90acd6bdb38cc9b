package spacetow.cli;

import crappy.world.WorldConfig;
import java.io.IOException;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.bench.SceneTuning;
import spacetow.files.OutputFile;
import spacetow.input.FormatException;
import spacetow.level.EnumNames;
import spacetow.trace.RecordingOptions;
import spacetow.trace.RunInfo;
import spacetow.trace.Runs;

/** {@code spacetow sim}: runs a plain engine scene (no game rules) and records it. */
@Command(name = "sim", mixinStandardHelpOptions = true,
        description = "Run a plain engine scene file (docs/scene-format.md, no game rules) and record it to an MCAP trace.")
final class SimCommand implements Callable<Integer> {
    /** Timed runs per meeting setting when {@code --tuned} chooses, as {@code tune}'s default. */
    private static final int TUNING_ROUNDS = 3;

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "SCENE.json", description = "Scene file.")
    Path scene;

    @Option(names = "--updates", required = true, paramLabel = "N", description = "Number of updates to run.")
    long updates;

    @Option(names = {"-o", "--out"}, required = true, paramLabel = "FILE",
            description = "Trace to write (.mcap), or - for standard output; written atomically.")
    Path out;

    @Mixin
    ForceOption force;

    @Mixin
    RecordingOptionsMixin recording;

    @Option(names = "--tuned", description = "Run at the setting `spacetow tune` chooses for the scene's stated accuracy"
            + " over these updates (the scene needs an \"accuracy\" object); --config entries still apply over it.")
    boolean tuned;

    @Override
    public Integer call() throws IOException {
        if (updates < 1 || updates > Integer.MAX_VALUE - 1) {
            throw new UserInputException("--updates must be from 1 to " + (Integer.MAX_VALUE - 1) + " but was " + updates);
        }
        String text = TraceFiles.text(scene, "scene");
        Map<String, String> overrides = tuned ? tunedOverrides(text) : recording.configOverrides();
        RunInfo run;
        try {
            run = Runs.scene(scene.getFileName().toString(), text, overrides, recording.oldSpellings());
        } catch (FormatException e) {
            throw new UserInputException(e.getMessage(), e);
        } catch (IllegalArgumentException e) {
            throw new UserInputException(e.getMessage(), e);
        }
        RecordingOptions options = recording.options();
        try (OutputFile file = Outputs.claimOrStandardOutput("--out", out, force.force(), List.of(scene))) {
            return TraceFiles.recordStoppable(spec, run, List.of(), updates, options, file, out);
        }
    }

    /** The solver knobs of the tuned setting, then every {@code --config} entry over them. */
    private Map<String, String> tunedOverrides(String text) {
        if (recording.preset != null) {
            throw new UserInputException("--tuned and --preset both choose the solver settings, expected one of them");
        }
        SceneTuning.Result result = SceneTuner.tune(SceneTuner.sceneWithAccuracy(scene, text, "--tuned"), updates,
                TUNING_ROUNDS, done -> {
                });
        SceneTuning.Candidate chosen = result.chosen().orElseThrow(() -> new UserInputException(
                "--tuned: no setting of the study's grid meets the accuracy " + scene + " states over " + updates
                        + " updates (spacetow tune shows the closest)"));
        spec.commandLine().getErr().println("sim: tuned setting " + SceneTuner.describe(chosen));
        WorldConfig config = chosen.config();
        Map<String, String> overrides = new LinkedHashMap<>();
        overrides.put("iterations", Integer.toString(config.iterations()));
        overrides.put("substeps", Integer.toString(config.substeps()));
        overrides.put("integrator", EnumNames.kebab(config.integrator()));
        RecordingOptionsMixin.putContacts(overrides, config.contacts());
        overrides.putAll(recording.configOverrides());
        return overrides;
    }
}
