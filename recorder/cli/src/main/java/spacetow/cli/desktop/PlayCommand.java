package spacetow.cli.desktop;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import spacetow.cli.ExitCode;
import spacetow.cli.ForceOption;
import spacetow.cli.LevelChoice;
import spacetow.cli.OldSpellingNotices;
import spacetow.cli.Outputs;
import spacetow.cli.UserInputException;
import spacetow.desktop.Attempts;
import spacetow.desktop.Play;
import spacetow.files.OutputFile;
import spacetow.level.LevelCatalog;

/**
 * {@code spacetow play [--level N | --level-file PATH] [--record FILE]}: SpaceTow in a window, from
 * its title screen with level N (or the level file's level, offered after the shipped ones) selected. With {@code --record}, every attempt at a level is recorded while it is
 * played (the first to FILE, later ones to FILE-2, FILE-3 ... beside it), so quitting only
 * completes the files; {@code spacetow replay FILE} verifies each bit for bit.
 */
@Command(name = "play", mixinStandardHelpOptions = true,
        description = "Play SpaceTow in a window (arrows or W/A/D fly, Space tows, Esc pauses, R restarts, H keys, "
                + "F11 fullscreen, F3 debug, M mute).")
public final class PlayCommand implements Callable<Integer> {
    @Option(names = "--level", paramLabel = "N", description = "Level selected on the title screen, from 1 (default 1).")
    Integer level;

    @Option(names = "--level-file", paramLabel = "PATH", description = "A level file of the documented format"
            + " (docs/level-design.md), offered after the shipped levels and selected.")
    Path levelFile;

    @Option(names = "--record", paramLabel = "FILE", description = "Record each attempt as a trace (.mcap): FILE, then FILE-2 ...")
    Path record;

    @Option(names = "--seed", paramLabel = "SEED", defaultValue = "" + spacetow.trace.Runs.DEFAULT_SEED,
            description = "Seed of the crash debris. Default: ${DEFAULT-VALUE}, as the goldens.")
    long seed;

    @Option(names = "--mute", description = "Start with sound off (M toggles it).")
    boolean mute;

    @Mixin
    ForceOption force;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws InterruptedException {
        LevelCatalog catalog = LevelCatalog.shipped();
        if (level != null && levelFile != null) {
            throw new UserInputException("--level and --level-file name two levels; give one of them");
        }
        if (level != null && (level < 1 || level > catalog.size())) {
            throw new UserInputException("--level must be from 1 to " + catalog.size() + " but was " + level);
        }
        // The level file is read and checked before anything else, so a bad one opens no window.
        String levelText = levelFile == null ? null : LevelChoice.levelFileText(levelFile, new OldSpellingNotices(spec));
        int selected = levelFile != null ? catalog.size() + 1 : level == null ? 1 : level;
        if (record == null) {
            DesktopFiles.requireDisplay("play");
            return play(withLevelFile(Attempts.unrecorded(seed), levelText), selected);
        }
        // The output rules (docs/cli.md#outputs) hold before the window opens, and the claim locks
        // FILE against a second writer until the first attempt, which takes it over, has written
        // it; each later attempt claims its own file in the same way while it is played.
        List<Path> inputs = levelFile == null ? List.of() : List.of(levelFile);
        try (OutputFile claimed = Outputs.claim("--record", record, force.force(), inputs)) {
            DesktopFiles.requireDisplay("play");
            return play(withLevelFile(Attempts.recordedTo(claimed, force.force(), inputs, seed), levelText), selected);
        } catch (IOException e) {
            throw Outputs.writeFailed("--record", record, e);
        }
    }

    private Attempts withLevelFile(Attempts attempts, String levelText) {
        return levelText == null ? attempts : attempts.withLevelFile(levelFile.getFileName().toString(), levelText);
    }

    private int play(Attempts attempts, int selected) throws InterruptedException {
        Play.run(attempts, selected, mute);
        PrintWriter out = spec.commandLine().getOut();
        for (String line : attempts.report()) {
            out.println(line);
        }
        if (record != null && attempts.report().isEmpty()) {
            spec.commandLine().getErr().println("spacetow: nothing recorded: no level was started");
        }
        return attempts.failed() ? ExitCode.INTERNAL : attempts.refused() ? ExitCode.BAD_INPUT : ExitCode.OK;
    }
}
