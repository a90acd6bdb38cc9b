package spacetow.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.files.OutputFile;
import spacetow.input.FormatException;
import spacetow.trace.RecordingOptions;
import spacetow.trace.RunInfo;
import spacetow.trace.Runs;

/** {@code spacetow sim}: runs a plain engine scene (no game rules) and records it. */
@Command(name = "sim", mixinStandardHelpOptions = true,
        description = "Run a plain engine scene file (docs/scene-format.md, no game rules) and record it to an MCAP trace.")
final class SimCommand implements Callable<Integer> {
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

    @Override
    public Integer call() throws IOException {
        if (updates < 1 || updates > Integer.MAX_VALUE - 1) {
            throw new UserInputException("--updates must be from 1 to " + (Integer.MAX_VALUE - 1) + " but was " + updates);
        }
        String text = TraceFiles.text(scene, "scene");
        RunInfo run;
        try {
            run = Runs.scene(scene.getFileName().toString(), text, recording.configOverrides(), recording.oldSpellings());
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
}
