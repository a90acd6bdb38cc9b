package spacetow.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import spacetow.golden.GoldenEntry;
import spacetow.golden.GoldenRepo;
import spacetow.golden.GoldenResult;
import spacetow.golden.GoldenVerifier;

/** {@code spacetow golden verify}: re-simulates every selected golden and prints a summary table. */
@Command(name = "verify", mixinStandardHelpOptions = true,
        description = {"Re-simulate each golden trace from its manifest entry and compare it bit for bit.",
                "A missing golden, or a file in golden/ the manifest does not list, fails too.",
                "Progress on a terminal only. Exit 0 when all match, 3 on any failure, 2 on bad input."})
final class GoldenVerifyCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--level", paramLabel = "N", description = "Only the goldens of level N.")
    Integer level;

    @Option(names = "--shard", paramLabel = "K/N", description = "Only the K-th of N shards (CI split), e.g. 1/3.")
    String shard;

    @Option(names = "--only", paramLabel = "NAME", split = ",", description = "Only these goldens (e.g. level1-complete).")
    List<String> only;

    @Option(names = "--root", paramLabel = "DIR", description = "Repository root. Default: the launcher's checkout, or the"
            + " nearest directory above the working directory with golden/manifest.json.")
    Path root;

    @Override
    public Integer call() {
        GoldenRepo repo = GoldenCommand.repo(root);
        List<GoldenEntry> entries = GoldenSelection.select(repo.manifest(), only, level, shard);
        PrintWriter out = spec.commandLine().getOut();
        GoldenVerifier verifier = new GoldenVerifier(repo);
        List<GoldenResult> results = new ArrayList<>();
        long start = System.nanoTime();
        for (int i = 0; i < entries.size(); i++) {
            GoldenEntry entry = entries.get(i);
            try (Progress progress = Progress.start(spec, "golden " + (i + 1) + "/" + entries.size() + " "
                    + entry.label(), verifier.updates(entry), "updates")) {
                results.add(verifier.verify(entry, progress::stepTo));
            }
        }
        List<String> orphans = repo.orphans();
        table(out, results);
        int failed = 0;
        for (GoldenResult r : results) {
            if (!r.ok()) {
                failed++;
                out.println();
                out.print(r.details());
            }
        }
        for (String orphan : orphans) {
            out.println();
            out.println("golden/" + orphan + " is not in the manifest: " + (orphan.endsWith(".partial")
                    || orphan.endsWith(".new") ? "left by an interrupted update; delete it or run golden update"
                    : "add a manifest entry for it or delete it"));
        }
        out.printf(Locale.ROOT, "%ngolden: %d of %d ok%s%s, %.1f s%n", results.size() - failed, results.size(),
                shard == null ? "" : " (shard " + shard + ")",
                orphans.isEmpty() ? "" : ", " + orphans.size() + " file(s) not in the manifest",
                (System.nanoTime() - start) / 1e9);
        out.flush();
        return failed == 0 && orphans.isEmpty() ? ExitCode.OK : ExitCode.DIVERGED;
    }

    private static void table(PrintWriter out, List<GoldenResult> results) {
        int width = "GOLDEN".length();
        for (GoldenResult r : results) {
            width = Math.max(width, r.entry().label().length());
        }
        String format = "%-" + width + "s  %7s  %7s  %s%n";
        out.printf(Locale.ROOT, format, "GOLDEN", "UPDATES", "TIME", "RESULT");
        for (GoldenResult r : results) {
            out.printf(Locale.ROOT, format, r.entry().label(), r.updates() == 0 ? "-" : Long.toString(r.updates()),
                    String.format(Locale.ROOT, "%.1f s", r.millis() / 1000.0),
                    r.ok() ? "ok" : r.status().name() + ": " + r.summary());
        }
    }
}
