package spacetow.cli.desktop;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.cli.ExitCode;
import spacetow.cli.UserInputException;
import spacetow.desktop.Play;
import spacetow.game.GameSession;
import spacetow.input.InputFrame;
import spacetow.input.InputScriptWriter;
import spacetow.level.LevelCatalog;
import spacetow.trace.DoubleBits;
import spacetow.trace.Recorder;
import spacetow.trace.RecordingOptions;
import spacetow.trace.RunInfo;
import spacetow.trace.Runs;
import spacetow.trace.TraceSessions;

/**
 * {@code spacetow play [--level N] [--record FILE]}: SpaceTow in a window. Without {@code --record}
 * the levels are played from N to the last. With it, level N alone is played (a trace holds one
 * level) and, after the player quits, the frames that drove every update are recorded as a trace,
 * re-simulated through the recorder, so {@code spacetow replay FILE} verifies it bit for bit.
 */
@Command(name = "play", mixinStandardHelpOptions = true,
        description = "Play SpaceTow in a window (arrows or W/A/D fly, Space tows, Esc pauses, F3 debug, M mute).")
public final class PlayCommand implements Callable<Integer> {
    @Option(names = "--level", paramLabel = "N", defaultValue = "1", description = "Level to start at, from 1 (default 1).")
    int level;

    @Option(names = "--record", paramLabel = "FILE", description = "Record the playthrough of level N as a trace (.mcap).")
    Path record;

    @Option(names = "--seed", paramLabel = "SEED", defaultValue = "" + spacetow.trace.Runs.DEFAULT_SEED,
            description = "Seed of the crash debris. Default: ${DEFAULT-VALUE}, as the goldens.")
    long seed;

    @Option(names = "--mute", description = "Start with sound off (M toggles it).")
    boolean mute;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException, InterruptedException {
        LevelCatalog catalog = LevelCatalog.shipped();
        if (level < 1 || level > catalog.size()) {
            throw new UserInputException("--level must be from 1 to " + catalog.size() + " but was " + level);
        }
        if (record != null) {
            DesktopFiles.requireOutputDirectory(record, "--record");
        }
        DesktopFiles.requireDisplay("play");
        PrintWriter out = spec.commandLine().getOut();
        if (record == null) {
            Play.run(new GameSession(catalog.levels(), level - 1, seed), "", mute);
            return ExitCode.OK;
        }
        GameSession session = TraceSessions.gameSession(run(List.of()));
        List<InputFrame> frames = Play.run(session,
                "recording level " + level + " to " + record.getFileName() + " (Esc, then Q, saves it)", mute);
        if (frames.isEmpty()) {
            spec.commandLine().getErr().println("spacetow: nothing recorded: the game was quit before its first update");
            return ExitCode.OK;
        }
        out.println("recording " + frames.size() + " updates of level " + level + " to " + record + " ...");
        Recorder.Result result = Recorder.record(run(frames), frames, frames.size(), RecordingOptions.defaults(), record);
        out.println("recorded " + result.updates() + " updates of level " + level + " to " + record
                + " (final state hash " + DoubleBits.hex64(result.finalHash()) + ")");
        return ExitCode.OK;
    }

    /** The run of level N played from {@code frames} from the keyboard. */
    private RunInfo run(List<InputFrame> frames) {
        return Runs.level(level, "keyboard", InputScriptWriter.write(frames), Map.of(), seed);
    }
}
