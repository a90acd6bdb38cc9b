package spacetow.cli.bench;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import spacetow.bench.AccuracyStudy;
import spacetow.cli.DeprecatedSpelling;
import spacetow.cli.ExitCode;
import spacetow.cli.Progress;
import spacetow.cli.ForceOption;
import spacetow.cli.Outputs;
import spacetow.cli.UserInputException;
import spacetow.files.ExclusiveLock;
import spacetow.files.OutputRefusedException;
import spacetow.files.OutputWriteException;

/**
 * {@code spacetow bench accuracy}: runs the speed-versus-accuracy study and writes its CSV,
 * Markdown tables and Pareto plots (docs/accuracy.md describes them).
 */
@Command(name = "accuracy", mixinStandardHelpOptions = true,
        description = "Run the speed-versus-accuracy study: reference scenes and levels over integrator × iterations × "
                + "sub-steps; write results.csv, stages.csv, results.md and one Pareto plot per scene into "
                + "target/bench/accuracy (or --out-dir); docs/accuracy is rewritten only with --write-docs.")
final class BenchAccuracyCommand implements Callable<Integer> {
    @Option(names = "--quick", description = "A small grid and a prefix of level 1 only (seconds, for tests); "
            + "the documented figures come from a full run.")
    boolean quick;

    @Option(names = "--out-dir", paramLabel = "DIR", description = "Output directory, created if missing (default: "
            + "target/bench/accuracy in the repository); files of an earlier study there are replaced only with --force.")
    Path outDir;

    @Option(names = "--out", paramLabel = "DIR", hidden = true, description = "Old spelling of --out-dir.")
    Path oldOut;

    @Option(names = "--write-docs", description = "Write into docs/accuracy in the repository, replacing the published"
            + " figures (a full run, then commit them with the change that moved them).")
    boolean writeDocs;

    @Mixin
    ForceOption force;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        outDir = DeprecatedSpelling.either(spec, "--out", "--out-dir", outDir, oldOut);
        Path root = RepoRoot.get();
        ReportDirectory report = ReportDirectory.choose(root, "accuracy", writeDocs, outDir, force.force());
        Path dir = report.dir();
        boolean replace = report.replace();
        if (!replace && Files.exists(dir.resolve("results.csv"))) {
            throw new UserInputException("--out-dir " + dir + " already holds a study (results.csv); pass -f/--force"
                    + " to replace it");
        }
        boolean created = !Files.exists(dir);
        Files.createDirectories(dir);
        List<Path> written;
        try {
            written = study(root, dir, replace);
        } catch (RuntimeException e) {
            if (created) {
                removeIfEmpty(dir);
            }
            throw e;
        }
        PrintWriter o = spec.commandLine().getOut();
        o.println("wrote " + written.size() + " files to " + dir);
        o.flush();
        return ExitCode.OK;
    }

    private List<Path> study(Path root, Path dir, boolean replace) throws IOException {
        PrintWriter lines = Progress.lines(spec);
        try (ExclusiveLock lock = Outputs.lockDirectory("--out-dir", dir)) {
            try (Progress progress = Progress.onTerminal(spec, "bench accuracy", AccuracyStudy.steps(quick), "steps")) {
                return AccuracyStudy.generate(quick, root, dir, replace, lines, progress::stepTo);
            }
        } catch (NoSuchFileException e) {
            throw new UserInputException(e.getFile() + ": no such file (is " + root + " the repository root?)", e);
        } catch (OutputRefusedException | OutputWriteException e) {
            throw new UserInputException("--out-dir " + e.getMessage(), e);
        }
    }

    /** A folder this run created and could not fill is not left behind; one with anything in it is kept. */
    private static void removeIfEmpty(Path dir) {
        try {
            Files.deleteIfExists(dir);
        } catch (IOException e) {
            // Not empty, or gone already: either way nothing of this run is left in it.
        }
    }

    /** Where the study goes: docs/accuracy only when asked by name, else --out-dir, else the build folder. */
}
