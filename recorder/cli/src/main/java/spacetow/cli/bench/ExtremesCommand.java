package spacetow.cli.bench;

import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import spacetow.bench.extremes.ExtremesReport;
import spacetow.cli.ExitCode;
import spacetow.cli.Progress;
import spacetow.cli.UserInputException;

/**
 * {@code spacetow bench extremes}: the engine's stability study at full length (docs/stability.md),
 * one line per case with its figure, its bound and whether it holds. A case that breaks is a
 * documented limit, not a failure of the command: the exit code is 0 whenever the study ran.
 * Rows are printed as they are measured, so a long run shows its progress.
 */
@Command(name = "extremes", mixinStandardHelpOptions = true,
        description = "Run the stability study: mass ratios, speeds, sizes, distance from the origin, stiff connectors, "
                + "long runs, deltaT range, bad input. Full length takes a few minutes.")
final class ExtremesCommand implements Callable<Integer> {
    @Option(names = "--long-updates", paramLabel = "N",
            description = "Updates of each long run (default 1000000, the published figure).")
    long longUpdates = ExtremesReport.Scale.FULL.longUpdates();

    @Option(names = "--shots", paramLabel = "N", description = "Shots per speed case (default 200).")
    int shots = ExtremesReport.Scale.FULL.shots();

    @Option(names = "--only", paramLabel = "NAME", split = ",",
            description = "Run only these extremes (comma-separated): mass, impact, speed, size, far, stiff, long, "
                    + "deltat, degenerate, nonfinite.")
    List<String> only = new ArrayList<>();

    @Option(names = "--markdown", description = "Print a Markdown table (as in docs/stability.md) instead of text lines.")
    boolean markdown;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        if (longUpdates < 1) {
            throw new UserInputException("--long-updates must be >= 1 but was " + longUpdates);
        }
        if (shots < 1) {
            throw new UserInputException("--shots must be >= 1 but was " + shots);
        }
        List<String> names = new ArrayList<>();
        for (String name : only) {
            String n = name.trim().toLowerCase(Locale.ROOT);
            if (!ExtremesReport.EXTREMES.contains(n)) {
                throw new UserInputException("--only: extreme must be one of " + String.join(", ", ExtremesReport.EXTREMES)
                        + " but was '" + name + "'");
            }
            names.add(n);
        }
        PrintWriter out = spec.commandLine().getOut();
        if (markdown) {
            ExtremesReport.markdownHeader().forEach(out::println);
        }
        int[] counts = new int[2];
        List<String> chosen = names.isEmpty() ? ExtremesReport.EXTREMES : names;
        // The extremes run in their fixed order; progress counts those whose rows have begun.
        Set<String> begun = new TreeSet<>();
        try (Progress progress = Progress.onTerminal(spec, "bench extremes", chosen.size(), "extremes")) {
            ExtremesReport.run(chosen, new ExtremesReport.Scale(longUpdates, shots), row -> {
                if (begun.add(row.extreme())) {
                    progress.stepTo(begun.size() - 1);
                }
                out.println(markdown ? ExtremesReport.markdown(row) : ExtremesReport.format(row));
                out.flush();
                counts[row.holds() ? 0 : 1]++;
            });
        }
        if (!markdown) {
            out.println(counts[0] + " cases hold, " + counts[1] + " break (documented limits: docs/stability.md)");
        }
        return ExitCode.OK;
    }
}
