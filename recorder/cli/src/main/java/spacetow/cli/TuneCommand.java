package spacetow.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.bench.SceneTuning;
import spacetow.level.AccuracyDef;
import spacetow.level.SceneDef;

/** {@code spacetow tune}: the cheapest setting of the accuracy study's grid that meets a scene's stated accuracy. */
@Command(name = "tune", mixinStandardHelpOptions = true,
        description = {"Find the cheapest setting of the accuracy study's grid at which a scene meets the accuracy its file"
                + " states (\"accuracy\", docs/scene-format.md), against a high-accuracy reference run of the scene; print"
                + " the choice with its measured cost and errors, and the cheapest grid point that fails.",
                "Exit 3 when no grid point meets the accuracy."})
final class TuneCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "SCENE.json", description = "Scene file with an \"accuracy\" object.")
    Path scene;

    @Option(names = "--updates", required = true, paramLabel = "N", description = "Updates of the run the accuracy is judged over.")
    long updates;

    @Option(names = "--rounds", paramLabel = "R", defaultValue = "3",
            description = "Timed runs of each setting that meets the accuracy; its cost is their median (default: ${DEFAULT-VALUE}).")
    int rounds;

    @Override
    public Integer call() {
        if (rounds < 1 || rounds > 100) {
            throw new UserInputException("--rounds must be from 1 to 100 but was " + rounds);
        }
        SceneDef def = SceneTuner.sceneWithAccuracy(scene, TraceFiles.text(scene, "scene"), "tune");
        SceneTuning.Result result = SceneTuner.tune(def, updates, rounds, done -> {
        });
        PrintWriter out = spec.commandLine().getOut();
        long meeting = result.candidates().stream().filter(SceneTuning.Candidate::meets).count();
        out.printf(Locale.ROOT, "scene %s: accuracy %s over %d updates; reference %s; %d grid points, %d meet it%n",
                scene.getFileName(), bounds(result.accuracy()), updates, result.reference(), result.candidates().size(),
                meeting);
        Optional<SceneTuning.Candidate> cheapestFailing = cheapestFailing(result);
        if (result.chosen().isEmpty()) {
            cheapestFailing.ifPresent(c -> out.println("cheapest: " + SceneTuner.describe(c)));
            out.println("no setting of the grid meets the accuracy");
            out.flush();
            return ExitCode.DIVERGED;
        }
        out.println("chosen " + SceneTuner.describe(result.chosen().get()));
        cheapestFailing.filter(c -> c.microsPerUpdate() < result.chosen().get().microsPerUpdate())
                .ifPresent(c -> out.println("cheapest that fails " + SceneTuner.describe(c)));
        out.flush();
        return ExitCode.OK;
    }

    private static Optional<SceneTuning.Candidate> cheapestFailing(SceneTuning.Result result) {
        return result.candidates().stream().filter(c -> !c.meets())
                .min(Comparator.comparingDouble(SceneTuning.Candidate::microsPerUpdate));
    }

    private static String bounds(AccuracyDef accuracy) {
        StringBuilder text = new StringBuilder();
        if (Double.isFinite(accuracy.position())) {
            text.append("position <= ").append(accuracy.position());
        }
        if (Double.isFinite(accuracy.energy())) {
            text.append(text.length() > 0 ? ", " : "").append("energy <= ").append(accuracy.energy());
        }
        return text.toString();
    }
}
