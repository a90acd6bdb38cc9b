package spacetow.cli.bench;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import spacetow.bench.AccuracyStudy;
import spacetow.cli.ExitCode;
import spacetow.cli.UserInputException;

/**
 * {@code spacetow bench accuracy}: runs the speed-versus-accuracy study and writes its CSV,
 * Markdown tables and Pareto plots (docs/accuracy.md describes them).
 */
@Command(name = "accuracy", mixinStandardHelpOptions = true,
        description = "Run the speed-versus-accuracy study: reference scenes and levels over integrator × iterations × "
                + "sub-steps; write results.csv, stages.csv, results.md and one Pareto plot per scene.")
final class BenchAccuracyCommand implements Callable<Integer> {
    @Option(names = "--quick", description = "A small grid and a prefix of level 1 only (seconds, for tests); "
            + "the documented figures come from a full run.")
    boolean quick;

    @Option(names = "--out", paramLabel = "DIR", description = "Output directory (default: docs/accuracy in the repository).")
    Path out;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        Path root = RepoRoot.get();
        Path dir = out != null ? out : root.resolve("docs").resolve("accuracy");
        if (Files.exists(dir) && !Files.isDirectory(dir)) {
            throw new UserInputException("--out " + dir + " exists and is not a directory");
        }
        PrintWriter err = spec.commandLine().getErr();
        List<Path> written;
        try {
            written = AccuracyStudy.generate(quick, root, dir, err);
        } catch (NoSuchFileException e) {
            throw new UserInputException(e.getFile() + ": no such file (is " + root + " the repository root?)", e);
        }
        PrintWriter o = spec.commandLine().getOut();
        o.println("wrote " + written.size() + " files to " + dir);
        o.flush();
        return ExitCode.OK;
    }
}
