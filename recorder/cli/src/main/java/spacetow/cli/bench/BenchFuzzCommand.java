package spacetow.cli.bench;

import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import spacetow.cli.ExitCode;
import spacetow.cli.Progress;
import spacetow.cli.UserInputException;
import spacetow.fuzz.FuzzReport;
import spacetow.fuzz.FuzzTarget;
import spacetow.fuzz.FuzzTargets;
import spacetow.fuzz.Fuzzer;

/**
 * {@code spacetow bench fuzz}: seeded mutation fuzzing of the MCAP readers, the level loader and
 * the input-script parser; one line per target with cases, outcomes and cases per second, then
 * each failing case. Exits 0 when every case ended as documented, 3 otherwise.
 */
@Command(name = "fuzz", mixinStandardHelpOptions = true,
        description = {"Fuzz the MCAP readers, the level loader and the input-script parser with seeded mutations:"
                + " every case must be read or rejected with the documented exception, within the per-case time bound.",
                "Prints target=<name> cases=<n> accepted=<n> rejected=<n> failures=<n> cases_per_s=<rate>"
                        + " slowest_ms=<ms> per target, then each failure with its case number.",
                "Exit 0 when there are no failures, 3 when there are."})
final class BenchFuzzCommand implements Callable<Integer> {
    @Option(names = "--target", paramLabel = "NAME", description = "mcap, level or input (repeatable; default: all three).")
    List<String> targets = new ArrayList<>();

    @Option(names = "--cases", paramLabel = "N", description = "Cases per target (default: ${DEFAULT-VALUE}).")
    long cases = 1_000_000;

    @Option(names = "--first-case", paramLabel = "I", description = "Number of the first case, to re-run one failing case (default: ${DEFAULT-VALUE}).")
    long firstCase;

    @Option(names = "--seed", paramLabel = "SEED", description = "Seed of the run (default: ${DEFAULT-VALUE}).")
    long seed = 11;

    @Option(names = "--case-limit-ms", paramLabel = "MS", description = "Time one case may take before it counts as a hang (default: ${DEFAULT-VALUE}).")
    long caseLimitMillis = 10_000;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        if (cases < 1) {
            throw new UserInputException("--cases must be >= 1 but was " + cases);
        }
        if (firstCase < 0) {
            throw new UserInputException("--first-case must be >= 0 but was " + firstCase);
        }
        if (caseLimitMillis < 1) {
            throw new UserInputException("--case-limit-ms must be >= 1 but was " + caseLimitMillis);
        }
        List<FuzzTarget> chosen = new ArrayList<>();
        for (String name : targets) {
            try {
                chosen.add(FuzzTargets.named(name));
            } catch (IllegalArgumentException e) {
                throw new UserInputException("--target " + e.getMessage(), e);
            }
        }
        if (chosen.isEmpty()) {
            chosen.addAll(FuzzTargets.all());
        }
        PrintWriter out = spec.commandLine().getOut();
        boolean failed = false;
        for (FuzzTarget target : chosen) {
            FuzzReport report;
            try (Progress progress = Progress.start(spec, "fuzzing " + target.name(), cases, "cases")) {
                report = new Fuzzer(target, caseLimitMillis).run(seed, firstCase, cases, progress::stepTo);
            }
            out.printf(Locale.ROOT, "target=%s seed=%d cases=%d accepted=%d rejected=%d failures=%d cases_per_s=%.0f"
                    + " slowest_ms=%.1f (case %d)%n", report.target(), report.seed(), report.cases(), report.accepted(),
                    report.rejected(), report.failures().size(), report.casesPerSecond(), report.slowestNanos() / 1e6,
                    report.slowestCase());
            for (String failure : report.failures()) {
                out.println("  FAILED " + failure);
            }
            out.flush();
            failed |= !report.ok();
        }
        return failed ? ExitCode.DIVERGED : ExitCode.OK;
    }
}
