package spacetow.cli;

import java.io.IOException;
import java.nio.file.Path;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.input.FormatException;
import spacetow.mcap.ReadOptions;
import spacetow.trace.Branch;
import spacetow.trace.Trace;
import spacetow.trace.TraceFormatException;

/**
 * {@code record --from-trace T --at N}: the options that go together, and the branch of T, every
 * way it can be refused as one line naming T.
 */
final class BranchStart {
    private BranchStart() {
    }

    /**
     * --from-trace and --at come together, and the run is the parent's: no level, configuration,
     * preset or seed of its own.
     */
    static void check(CommandSpec spec, LevelChoice level, RecordingOptionsMixin recording, Path fromTrace, Long at) {
        if (fromTrace == null) {
            if (at != null) {
                throw new UserInputException("--at needs --from-trace: the trace whose run continues from update " + at);
            }
            return;
        }
        if (at == null) {
            throw new UserInputException("--from-trace needs --at N: the update of " + fromTrace + " to continue from");
        }
        boolean seed = spec.commandLine().getParseResult().hasMatchedOption("--seed");
        if (!level.inputs().isEmpty() || level.number(0) != 0 || !recording.configOverrides().isEmpty() || seed) {
            throw new UserInputException("--from-trace continues " + fromTrace + " with its own level, configuration"
                    + " and seed; leave out --level, --level-file, --config, --preset and --seed");
        }
    }

    /** The branch of {@code fromTrace} after update {@code at}, driven by the input script named {@code input}. */
    static Branch branch(Path fromTrace, long at, String input, String scriptText) throws IOException {
        Trace parent = TraceFiles.read(fromTrace, ReadOptions.defaults());
        try {
            return Branch.of(parent, fromTrace, at, input, scriptText);
        } catch (IllegalArgumentException | TraceFormatException e) {
            throw new UserInputException(fromTrace + ": " + e.getMessage(), e);
        } catch (FormatException e) {
            throw new UserInputException(fromTrace + ": the embedded level does not parse: " + e.getMessage(), e);
        }
    }
}
