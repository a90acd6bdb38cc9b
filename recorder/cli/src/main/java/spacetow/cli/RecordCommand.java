package spacetow.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.input.FormatException;
import spacetow.input.InputScript;
import spacetow.trace.RunInfo;
import spacetow.trace.Runs;

/** {@code spacetow record}: plays a level from an input script headless and records the trace. */
@Command(name = "record", mixinStandardHelpOptions = true,
        description = "Play a level from an input script (no window) and record every update to an MCAP trace.")
final class RecordCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--level", required = true, paramLabel = "N", description = "Level number, 1-based.")
    int level;

    @Option(names = "--input", required = true, paramLabel = "SCRIPT", description = "Input script (docs/input-format.md).")
    Path input;

    @Option(names = "--out", required = true, paramLabel = "FILE", description = "Trace to write (.mcap); written atomically.")
    Path out;

    @Option(names = "--seed", paramLabel = "SEED", defaultValue = "0", description = "Seed for the debris. Default: ${DEFAULT-VALUE}.")
    long seed;

    @Mixin
    RecordingOptionsMixin recording;

    @Override
    public Integer call() throws IOException {
        String text = TraceFiles.text(input, "input script");
        InputScript script;
        try {
            script = InputScript.parse(input.toString(), text);
        } catch (FormatException e) {
            throw new UserInputException(e.getMessage(), e);
        }
        if (script.size() == 0) {
            throw new UserInputException("input script " + input + " has no frames, expected at least one update");
        }
        RunInfo run;
        try {
            run = Runs.level(level, input.getFileName().toString(), text, recording.configOverrides(), seed);
        } catch (IllegalArgumentException e) {
            throw new UserInputException(e.getMessage(), e);
        }
        TraceFiles.checkOutput(out);
        return TraceFiles.recordStoppable(run, script.frames(), script.size(), recording.options(), out,
                spec.commandLine().getOut());
    }
}
