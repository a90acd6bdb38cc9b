package spacetow.cli.bench;

import java.io.IOException;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.cli.ExitCode;
import spacetow.cli.UserInputException;
import spacetow.trace.RecordBench;

/**
 * {@code spacetow bench record}: what recording a trace costs (time, allocation, size of format 2
 * against format 1) and how fast both formats replay, per level, at the defaults and at {@code fast}
 * (see {@link RecordBench}).
 */
@Command(name = "record", mixinStandardHelpOptions = true,
        description = "Recording overhead (simulate+record against simulate only), allocation per update, format 2"
                + " size against format 1, and replay speed of both, for each level at the defaults and at fast;"
                + " then where the bytes of a golden go.")
final class BenchRecordCommand implements Callable<Integer> {
    @Option(names = "--runs", paramLabel = "N", defaultValue = "5",
            description = "Measured runs per figure (the median is printed), after one warm-up. Default: ${DEFAULT-VALUE}.")
    int runs;

    @Option(names = "--sizes", description = "Only where the bytes of golden/level1-complete.mcap go: records by type,"
            + " channels, and each /state field's cost at zstd 19, the goldens' level (seconds, not minutes).")
    boolean sizes;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        if (runs < 1) {
            throw new UserInputException("--runs must be >= 1 but was " + runs);
        }
        if (!sizes) {
            RecordBench.report(spec.commandLine().getOut(), RepoRoot.get(), runs);
        }
        RecordBench.sizes(spec.commandLine().getOut(), RepoRoot.get());
        return ExitCode.OK;
    }
}
