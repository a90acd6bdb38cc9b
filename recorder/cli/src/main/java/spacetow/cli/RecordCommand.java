package spacetow.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.files.OutputFile;
import spacetow.input.FormatException;
import spacetow.input.InputScript;
import spacetow.trace.Branch;
import spacetow.trace.Recorder;
import spacetow.trace.RecordingOptions;
import spacetow.trace.RunInfo;

/** {@code spacetow record}: plays a level from an input script headless and records the trace. */
@Command(name = "record", mixinStandardHelpOptions = true,
        description = "Play a level (shipped, or any level file) from an input script, with no window, and record"
                + " every update to an MCAP trace.")
final class RecordCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Mixin
    LevelChoice level;

    @Option(names = "--input", required = true, paramLabel = "SCRIPT", description = "Input script (docs/input-format.md).")
    Path input;

    @Option(names = {"-o", "--out"}, required = true, paramLabel = "FILE",
            description = "Trace to write (.mcap), or - for standard output; written atomically.")
    Path out;

    @Mixin
    ForceOption force;

    @Option(names = "--seed", paramLabel = "SEED", defaultValue = "" + spacetow.trace.Runs.DEFAULT_SEED,
            description = "Seed for the debris. Default: ${DEFAULT-VALUE}, as the goldens.")
    long seed;

    @Mixin
    RecordingOptionsMixin recording;

    @Option(names = "--from-trace", paramLabel = "TRACE",
            description = "Continue the run of this game trace from update --at with the inputs of --input instead of"
                    + " recording from the start: the level, configuration and seed are the trace's, and the new trace"
                    + " starts with a keyframe and names its parent (docs/trace-format.md, Branching).")
    Path fromTrace;

    @Option(names = "--at", paramLabel = "N", description = "With --from-trace: the update of TRACE to continue from"
            + " (the first frame of --input drives update N + 1).")
    Long at;

    private List<Path> inputs() {
        List<Path> inputs = new java.util.ArrayList<>(level.inputs());
        inputs.add(input);
        if (fromTrace != null) {
            inputs.add(fromTrace);
        }
        return inputs;
    }

    @Override
    public Integer call() throws IOException {
        BranchStart.check(spec, level, recording, fromTrace, at);
        level.check(fromTrace == null);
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
        RecordingOptions options = recording.options();
        if (fromTrace != null) {
            Branch branch = BranchStart.branch(fromTrace, at, input.getFileName().toString(), text);
            try (OutputFile file = Outputs.claimOrStandardOutput("--out", out, force.force(), inputs())) {
                return TraceFiles.recordStoppable(spec, branch.run(), script.size(), file, out,
                        (progress, stop) -> Recorder.record(branch, script.frames(), options, file,
                                k -> progress.accept(k - branch.at()), stop));
            }
        }
        RunInfo run = level.run(1, input.getFileName().toString(), text, recording.configOverrides(), seed,
                recording.oldSpellings());
        try (OutputFile file = Outputs.claimOrStandardOutput("--out", out, force.force(), inputs())) {
            return TraceFiles.recordStoppable(spec, run, script.frames(), script.size(), options, file, out);
        }
    }
}
