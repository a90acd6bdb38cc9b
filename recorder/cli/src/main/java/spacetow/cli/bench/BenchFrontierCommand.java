package spacetow.cli.bench;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import spacetow.bench.ReferencePoint;
import spacetow.bench.SceneBenchmark;
import spacetow.bench.SceneFrontier;
import spacetow.cli.ExitCode;
import spacetow.cli.ForceOption;
import spacetow.cli.Outputs;
import spacetow.cli.UserInputException;
import spacetow.files.ExclusiveLock;
import spacetow.files.OutputRefusedException;
import spacetow.files.OutputWriteException;

/**
 * {@code spacetow bench frontier}: our presets on the bench scenes beside Box2D v3's committed
 * points, one plot per scene, and which of our settings dominate each Box2D point (docs/bench.md).
 */
@Command(name = "frontier", mixinStandardHelpOptions = true,
        description = "Run the bench scenes at the presets fast and balanced and the study's operating points (and any "
                + "--setting), sleeping off and on, beside Box2D v3's "
                + "committed points (docs/accuracy/box2d-scenes.csv): print every point and, per Box2D point, "
                + "dominated_by=<our settings no slower and no less accurate, or none>; write frontier.csv and "
                + "<scene>.png into target/bench/frontier (or --out-dir); docs/accuracy/frontier only with --write-docs.")
final class BenchFrontierCommand implements Callable<Integer> {
    @Parameters(arity = "0..*", paramLabel = "SCENE", description = "rain, pyramid or cave (default: all three).")
    List<String> scenes;

    @Option(names = "--quick", description = "Preset fast (and any --setting) only, for tests; the documented figures "
            + "come from a full run.")
    boolean quick;

    @Option(names = "--setting", paramLabel = "SETTING", description = "Also run this setting, sleeping off and on, "
            + "spelt integrator/iterations/substeps/velocity passes/position passes/timing as the accuracy study labels "
            + "its points, e.g. sie/1/1/4/1/this or soft/1/4/1/3/relax (repeatable).")
    List<String> settings = new ArrayList<>();

    @Option(names = "--box2d", paramLabel = "FILE", description = "Box2D's points, as scripts/reference-engines/box2d.sh "
            + "--csv writes them (default: docs/accuracy/box2d-scenes.csv in the repository).")
    Path box2d;

    @Option(names = "--out-dir", paramLabel = "DIR", description = "Output directory, created if missing (default: "
            + "target/bench/frontier in the repository); earlier files there are replaced only with --force.")
    Path outDir;

    @Option(names = "--write-docs", description = "Write into docs/accuracy/frontier in the repository, replacing the "
            + "published plots.")
    boolean writeDocs;

    @Mixin
    ForceOption force;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        List<String> chosen = scenes == null || scenes.isEmpty() ? SceneBenchmark.names() : scenes;
        for (String scene : chosen) {
            if (!SceneBenchmark.names().contains(scene)) {
                throw new UserInputException("scene must be one of " + String.join(", ", SceneBenchmark.names())
                        + " but was " + scene);
            }
        }
        try {
            SceneFrontier.checkSettings(settings);
        } catch (IllegalArgumentException e) {
            throw new UserInputException("--setting: " + e.getMessage(), e);
        }
        Path root = RepoRoot.get();
        Path file = box2d != null ? box2d : root.resolve("docs").resolve("accuracy").resolve("box2d-scenes.csv");
        List<ReferencePoint> reference = reference(file);
        ReportDirectory report = ReportDirectory.choose(root, "frontier", writeDocs, outDir, force.force());
        Path dir = report.dir();
        boolean replace = report.replace();
        PrintWriter out = spec.commandLine().getOut();
        Files.createDirectories(dir);
        List<Path> written;
        try (ExclusiveLock lock = Outputs.lockDirectory("--out-dir", dir)) {
            written = SceneFrontier.run(chosen, reference, quick, settings, dir, replace, out);
        } catch (OutputRefusedException | OutputWriteException e) {
            throw new UserInputException("--out-dir " + e.getMessage(), e);
        }
        out.println("wrote " + written.size() + " files to " + dir);
        out.flush();
        return ExitCode.OK;
    }

    private static List<ReferencePoint> reference(Path file) throws IOException {
        try {
            return ReferencePoint.read(file);
        } catch (NoSuchFileException e) {
            throw new UserInputException("--box2d " + file + ": no such file", e);
        } catch (IllegalArgumentException e) {
            throw new UserInputException(e.getMessage(), e);
        }
    }
}
