package spacetow.cli.bench;

import java.io.IOException;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.cli.ExitCode;
import spacetow.cli.UserInputException;
import spacetow.trace.RecordBench;
import spacetow.trace.RecordBenchRows;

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

    @Option(names = "--rows", paramLabel = "ROW", split = ",", description = "Only these rows (the first column"
            + " without its spaces): level1, level1+c, level1+fc, level2, level3, 1000body, 1000+f, longplay; e.g."
            + " --rows level1,level1+fc for a paired rerun of two rows. Default: every row.")
    List<String> rows = RecordBenchRows.NAMES;

    @Option(names = "--preset", paramLabel = "PRESET", split = ",", description = "Only the rows at these presets:"
            + " default (the engine defaults), fast. Long play runs at default only. Default: both.")
    List<String> presets = RecordBenchRows.PRESETS;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        if (runs < 1) {
            throw new UserInputException("--runs must be >= 1 but was " + runs);
        }
        try {
            RecordBenchRows.checkNames(rows);
        } catch (IllegalArgumentException e) {
            throw new UserInputException("--rows: " + e.getMessage(), e);
        }
        try {
            RecordBenchRows.checkPresets(presets);
        } catch (IllegalArgumentException e) {
            throw new UserInputException("--preset: " + e.getMessage(), e);
        }
        RecordBenchRows selected = new RecordBenchRows(rows, presets);
        if (!sizes) {
            RecordBench.report(spec.commandLine().getOut(), RepoRoot.get(), runs, selected);
        }
        RecordBench.sizes(spec.commandLine().getOut(), RepoRoot.get());
        return ExitCode.OK;
    }
}
