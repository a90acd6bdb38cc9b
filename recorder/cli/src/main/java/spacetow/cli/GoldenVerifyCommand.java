package spacetow.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import spacetow.golden.GoldenEntry;
import spacetow.golden.GoldenException;
import spacetow.golden.GoldenRepo;
import spacetow.golden.GoldenResult;
import spacetow.golden.GoldenVerifier;

/** {@code spacetow golden verify}: re-simulates every selected golden and prints a summary table. */
@Command(name = "verify", mixinStandardHelpOptions = true,
        description = {"Re-simulate each golden trace from its manifest entry and compare it bit for bit.",
                "Outside CI a golden that differs (or is missing) is recorded as pending for review.",
                "In CI nothing is written to golden/ and pending goldens fail.",
                "A file in golden/ the manifest does not list fails too. Progress on a terminal only.",
                "Exit 0 when all match, 3 on any failure, 2 on bad input."})
final class GoldenVerifyCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--level", paramLabel = "N", description = "Only the goldens of level N.")
    Integer level;

    @Option(names = "--shard", paramLabel = "K/N", description = "Only the K-th of N shards (CI split), e.g. 1/3.")
    String shard;

    @Option(names = "--only", paramLabel = "NAME", split = ",",
            description = "Only these goldens: level1-crash, golden/level1-crash.mcap, level1/level1-crash or a glob (level1-*).")
    List<String> only;

    @Option(names = {"-j", "--jobs"}, paramLabel = "N",
            description = "Verify N goldens at a time. Default: the available cores. Output order is the manifest's.")
    Integer jobs;

    @Mixin
    GoldenContext golden;

    @Mixin
    ReportOptions reports;

    @Option(names = "--html", paramLabel = "DIR",
            description = "Also write a self-contained HTML report (story, event timeline, error plots) to DIR/index.html.")
    Path html;

    /** Whether to show progress; a terminal only, so piped output stays a clean table. */
    boolean progress = Terminal.interactive();

    @Override
    public Integer call() throws IOException {
        GoldenRepo repo = golden.repo();
        List<GoldenEntry> entries = GoldenSelection.select(repo.manifest(), only, level, shard);
        boolean inCi = golden.ciOn();
        GoldenVerifier verifier = new GoldenVerifier(repo, !inCi);
        for (GoldenEntry entry : entries) {
            try {
                verifier.check(entry);
            } catch (GoldenException e) {
                throw new UserInputException(e.getMessage(), e);
            }
        }
        reports.checkOutputs(entries.stream().map(repo::golden).toList());
        if (html != null) {
            HtmlReport.checkOutput(html);
        }
        long start = System.nanoTime();
        List<GoldenResult> results;
        try (Progress shown = progress ? Progress.start(spec, "golden verify", ParallelVerify.updates(verifier, entries),
                "updates") : Progress.none()) {
            results = new ParallelVerify(verifier, entries, jobs(), shown).run();
        }
        List<String> pending = pendingNames(repo);
        GoldenVerifyOutcome outcome = new GoldenVerifyOutcome(repo, results, repo.orphans(), inCi ? pending : List.of(),
                inCi ? List.of() : pending, inCi, shard, (System.nanoTime() - start) / 1e9);
        PrintWriter out = spec.commandLine().getOut();
        out.print(reports.json ? outcome.json() : outcome.text());
        reports.writeJunit("golden", outcome.junitCases());
        if (html != null) {
            Path index = HtmlReport.write("--html", html, "golden verify", outcome.html());
            if (!reports.json) {
                out.println("html: " + index);
            }
        }
        out.flush();
        return outcome.passed() ? ExitCode.OK : ExitCode.DIVERGED;
    }

    private static List<String> pendingNames(GoldenRepo repo) {
        try {
            return repo.pending().names();
        } catch (GoldenException e) {
            throw new UserInputException(e.getMessage(), e);
        }
    }

    private int jobs() {
        if (jobs == null) {
            return Runtime.getRuntime().availableProcessors();
        }
        if (jobs < 1) {
            throw new UserInputException("--jobs must be >= 1 but was " + jobs);
        }
        return jobs;
    }

    static String seconds(long millis) {
        return String.format(Locale.ROOT, "%.1f s", millis / 1000.0);
    }

}
