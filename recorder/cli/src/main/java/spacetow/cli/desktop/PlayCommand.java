package spacetow.cli.desktop;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.cli.ExitCode;
import spacetow.cli.UserInputException;
import spacetow.desktop.Attempts;
import spacetow.desktop.Play;
import spacetow.level.LevelCatalog;

/**
 * {@code spacetow play [--level N] [--record FILE]}: SpaceTow in a window, from its title screen
 * with level N selected. With {@code --record}, every attempt at a level is recorded while it is
 * played (the first to FILE, later ones to FILE-2, FILE-3 ... beside it), so quitting only
 * completes the files; {@code spacetow replay FILE} verifies each bit for bit.
 */
@Command(name = "play", mixinStandardHelpOptions = true,
        description = "Play SpaceTow in a window (arrows or W/A/D fly, Space tows, Esc pauses, R restarts, H keys, "
                + "F11 fullscreen, F3 debug, M mute).")
public final class PlayCommand implements Callable<Integer> {
    @Option(names = "--level", paramLabel = "N", defaultValue = "1", description = "Level selected on the title screen, from 1 (default 1).")
    int level;

    @Option(names = "--record", paramLabel = "FILE", description = "Record each attempt as a trace (.mcap): FILE, then FILE-2 ...")
    Path record;

    @Option(names = "--seed", paramLabel = "SEED", defaultValue = "" + spacetow.trace.Runs.DEFAULT_SEED,
            description = "Seed of the crash debris. Default: ${DEFAULT-VALUE}, as the goldens.")
    long seed;

    @Option(names = "--mute", description = "Start with sound off (M toggles it).")
    boolean mute;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws InterruptedException {
        LevelCatalog catalog = LevelCatalog.shipped();
        if (level < 1 || level > catalog.size()) {
            throw new UserInputException("--level must be from 1 to " + catalog.size() + " but was " + level);
        }
        if (record != null) {
            DesktopFiles.requireOutputDirectory(record, "--record");
        }
        DesktopFiles.requireDisplay("play");
        Attempts attempts = record == null ? Attempts.unrecorded(seed) : Attempts.recordedTo(record, seed);
        Play.run(attempts, level, mute);
        PrintWriter out = spec.commandLine().getOut();
        for (String line : attempts.report()) {
            out.println(line);
        }
        if (record != null && attempts.report().isEmpty()) {
            spec.commandLine().getErr().println("spacetow: nothing recorded: no level was started");
        }
        return attempts.failed() ? ExitCode.INTERNAL : ExitCode.OK;
    }
}
