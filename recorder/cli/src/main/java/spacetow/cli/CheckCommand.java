package spacetow.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.input.Echo;
import spacetow.input.FormatException;
import spacetow.level.SceneDef;
import spacetow.level.SceneFiles;

/**
 * {@code spacetow check}: scene and level files read and checked as {@code sim} and
 * {@code record --level-file} read them, without building or running anything, so a file of any
 * size is accepted or refused within the reader's bounds (docs/scene-format.md#limits).
 */
@Command(name = "check", mixinStandardHelpOptions = true,
        description = "Check scene and level files (docs/scene-format.md) without running them: one line per valid file;"
                + " the first mistake is the error (exit 2).")
final class CheckCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(arity = "1..*", paramLabel = "FILE", description = "Scene or level files (.json).")
    List<Path> files;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        OldSpellingNotices notices = new OldSpellingNotices(spec);
        for (Path file : files) {
            String text = TraceFiles.text(file, "scene or level");
            SceneFiles.Checked checked;
            try {
                checked = SceneFiles.check(file.getFileName().toString(), text, notices);
            } catch (FormatException e) {
                throw new UserInputException(e.getMessage(), e);
            }
            SceneDef scene = checked.scene();
            out.println(file + ": " + checked.kind() + " " + Echo.quote(scene.name()) + ", " + count(scene.bodies(), "body",
                    "bodies") + ", " + count(scene.connectors(), "connector", "connectors") + ", "
                    + count(scene.joints(), "joint", "joints"));
            out.flush();
        }
        return ExitCode.OK;
    }

    private static String count(List<?> items, String one, String many) {
        return items.size() + " " + (items.size() == 1 ? one : many);
    }
}
