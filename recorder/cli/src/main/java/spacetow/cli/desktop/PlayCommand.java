package spacetow.cli.desktop;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.cli.ExitCode;
import spacetow.cli.ForceOption;
import spacetow.cli.LevelChoice;
import spacetow.cli.Outputs;
import spacetow.cli.UserInputException;
import spacetow.desktop.Play;
import spacetow.files.OutputFile;
import spacetow.game.GameSession;
import spacetow.input.InputFrame;
import spacetow.input.InputScriptWriter;
import spacetow.level.LevelDef;
import spacetow.trace.DoubleBits;
import spacetow.trace.Recorder;
import spacetow.trace.RecordingOptions;
import spacetow.trace.RunInfo;
import spacetow.trace.TraceSessions;

/**
 * {@code spacetow play [--level N] [--record FILE]}: SpaceTow in a window. Without {@code --record}
 * the levels are played from N to the last. With it, level N alone is played (a trace holds one
 * level) and, after the player quits, the frames that drove every update are recorded as a trace,
 * re-simulated through the recorder, so {@code spacetow replay FILE} verifies it bit for bit.
 */
@Command(name = "play", mixinStandardHelpOptions = true,
        description = "Play SpaceTow in a window (arrows or W/A/D fly, Space tows, Esc pauses, F3 debug, M mute),"
                + " from level N (default 1) or a level file of your own.")
public final class PlayCommand implements Callable<Integer> {
    @Mixin
    LevelChoice choice;

    @Option(names = "--record", paramLabel = "FILE", description = "Record the playthrough of level N as a trace (.mcap).")
    Path record;

    @Option(names = "--seed", paramLabel = "SEED", defaultValue = "0", description = "Seed of the crash debris (default 0).")
    long seed;

    @Option(names = "--mute", description = "Start with sound off (M toggles it).")
    boolean mute;

    @Mixin
    ForceOption force;

    @Spec
    CommandSpec spec;

    /** The shipped level number (for messages), once the choice is checked. */
    private int level;

    @Override
    public Integer call() throws IOException, InterruptedException {
        choice.check(false);
        level = choice.number(1);
        List<LevelDef> levels = choice.levels();
        if (choice.file() == null && (level < 1 || level > levels.size())) {
            throw new UserInputException("--level must be from 1 to " + levels.size() + " but was " + level);
        }
        if (record == null) {
            DesktopFiles.requireDisplay("play");
            Play.run(new GameSession(levels, choice.file() == null ? level - 1 : 0, seed), "", mute);
            return ExitCode.OK;
        }
        try (OutputFile trace = Outputs.claim("--record", record, force.force(), choice.inputs())) {
            DesktopFiles.requireDisplay("play");
            return playAndRecord(trace);
        }
    }

    /** Plays level N alone and records its frames to {@code trace}, held since before the window opened. */
    private int playAndRecord(OutputFile trace) throws IOException, InterruptedException {
        PrintWriter out = spec.commandLine().getOut();
        GameSession session = TraceSessions.gameSession(run(List.of()));
        List<InputFrame> frames = Play.run(session,
                "recording level " + level + " to " + record.getFileName() + " (Esc, then Q, saves it)", mute);
        if (frames.isEmpty()) {
            spec.commandLine().getErr().println("spacetow: nothing recorded: the game was quit before its first update");
            return ExitCode.OK;
        }
        out.println("recording " + frames.size() + " updates of level " + level + " to " + record + " ...");
        Recorder.Result result;
        try {
            result = Recorder.record(run(frames), frames, frames.size(), RecordingOptions.defaults(), trace);
        } catch (IOException e) {
            throw Outputs.writeFailed("--record", record, e);
        }
        out.println("recorded " + result.updates() + " updates of level " + level + " to " + record
                + " (final state hash " + DoubleBits.hex64(result.finalHash()) + ")");
        return ExitCode.OK;
    }

    /** The run of the chosen level played from {@code frames} from the keyboard. */
    private RunInfo run(List<InputFrame> frames) {
        return choice.run(1, "keyboard", InputScriptWriter.write(frames), Map.of(), seed);
    }
}
