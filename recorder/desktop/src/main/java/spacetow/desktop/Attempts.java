package spacetow.desktop;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import spacetow.game.GameSession;
import spacetow.level.LevelCatalog;
import spacetow.level.LevelDef;
import spacetow.level.SceneFiles;
import spacetow.trace.DoubleBits;
import spacetow.trace.LiveRecording;
import spacetow.trace.Recorder;
import spacetow.trace.RecordingOptions;
import spacetow.trace.RunInfo;
import spacetow.trace.Runs;
import spacetow.trace.TraceSessions;

/**
 * How the window starts a try at a level, and what became of the recordings. Every attempt plays
 * one level from its start in a session built as the replayer builds it (the shipped level's
 * text, its world configuration, the seed). When recording, each attempt is a trace of its own:
 * the first goes to the file given, later ones (after a restart or the next level) to the same
 * name with {@code -2}, {@code -3} ... before the extension, so no attempt overwrites another.
 * The levels are the shipped ones and, after them, a level file when one was given
 * ({@link #withLevelFile}).
 */
public final class Attempts {
    private final long seed;
    private final Path recordTo;
    /** Where F5 puts a recording started in the middle of play when no --record file was given. */
    private final Path midPlayFolder;
    private final List<PlayableLevel> levels = new ArrayList<>();
    /** The level file's name and text when one was given (the last of {@link #levels}), else null. */
    private String fileName;
    private String fileText;
    private final List<String> report = new ArrayList<>();
    private int recorded;
    private boolean failed;

    private Attempts(long seed, Path recordTo, Path midPlayFolder) {
        this.seed = seed;
        this.recordTo = recordTo;
        this.midPlayFolder = midPlayFolder;
        List<LevelDef> shipped = LevelCatalog.shipped().levels();
        for (int i = 0; i < shipped.size(); i++) {
            levels.add(PlayableLevel.shipped(i + 1, shipped.get(i)));
        }
    }

    /** Attempts that are played and not recorded (unless F5 starts a recording: in the working folder). */
    public static Attempts unrecorded(long seed) {
        return unrecorded(seed, Path.of(""));
    }

    /** As above, recordings started with F5 going to {@code midPlayFolder}. */
    static Attempts unrecorded(long seed, Path midPlayFolder) {
        return new Attempts(seed, null, midPlayFolder);
    }

    /** Attempts each recorded as a trace: the first to {@code file}, later ones beside it. */
    public static Attempts recordedTo(Path file, long seed) {
        return new Attempts(seed, file, file.toAbsolutePath().getParent());
    }

    /**
     * Adds the level of a level file after the shipped ones (parsed here: a file that is not a
     * valid level throws {@link spacetow.input.FormatException} naming file, line and column).
     * Returns this.
     */
    public Attempts withLevelFile(String name, String text) {
        if (fileName != null) {
            throw new IllegalStateException("a level file was already added: " + fileName);
        }
        levels.add(PlayableLevel.fromFile(name, SceneFiles.parseLevel(name, text)));
        fileName = name;
        fileText = text;
        return this;
    }

    /** Number of shipped levels. */
    static int levels() {
        return LevelCatalog.shipped().size();
    }

    /** Every level the title screen offers, in order: the shipped ones, then the level file's. */
    List<PlayableLevel> choices() {
        return List.copyOf(levels);
    }

    /**
     * A new attempt at level {@code number} (1-based, of {@link #choices}); with {@code assist},
     * the level's text gains the flight assist ({@link FlightAssist}), so a recording carries it
     * and replays exactly.
     */
    Attempt start(int number, boolean assist) throws IOException {
        RunInfo level = number <= levels() ? Runs.level(number, "keyboard", "", Map.of(), seed)
                : Runs.levelFile(fileName, fileText, "keyboard", "", Map.of(), seed);
        RunInfo base = assist ? FlightAssist.applied(level) : level;
        // The input script is not known when the file starts: its hash is left empty.
        RunInfo run = new RunInfo(base.kind(), base.sourceFile(), base.sourceText(), base.config(), base.seed(),
                "keyboard", "");
        if (recordTo == null) {
            GameSession session = TraceSessions.gameSession(run);
            return new Attempt(number, run, session, null, assist);
        }
        recorded++;
        LiveRecording recording = LiveRecording.start(run, RecordingOptions.defaults(), fileOf(recorded));
        return new Attempt(number, run, recording.session(), recording, assist);
    }

    /**
     * Starts recording {@code attempt}, played unrecorded so far, from its current state (F5 in the
     * window), to {@code level<N>-from-<update>.mcap} in the working folder (beside the
     * {@code --record} file when one was given), never over an existing file.
     * Returns the file, or null when the attempt is recorded already. An attempt that has not made
     * its first update is recorded from the start as usual.
     */
    Path recordFromHere(Attempt attempt) throws IOException {
        if (attempt.isRecorded()) {
            return null;
        }
        GameSession playing = attempt.session();
        Path file = midPlayFile(attempt.levelNumber(), playing.updates());
        LiveRecording recording = playing.updates() == 0
                ? LiveRecording.start(attempt.run(), RecordingOptions.defaults(), file)
                : LiveRecording.startFrom(attempt.run(), RecordingOptions.defaults(), file, playing);
        attempt.recordFromHere(recording);
        return file;
    }

    /** A file that does not exist yet for a recording started at {@code update} of level {@code number}. */
    private Path midPlayFile(int number, int update) {
        Path folder = midPlayFolder;
        String stem = "level" + number + "-from-" + update;
        Path file = folder.resolve(stem + ".mcap");
        for (int n = 2; Files.exists(file, java.nio.file.LinkOption.NOFOLLOW_LINKS); n++) {
            file = folder.resolve(stem + "-" + n + ".mcap");
        }
        return file;
    }

    /** The file of the {@code n}th recorded attempt. */
    Path fileOf(int n) {
        if (n == 1) {
            return recordTo;
        }
        String name = recordTo.getFileName().toString();
        int dot = name.lastIndexOf('.');
        String renamed = dot > 0 ? name.substring(0, dot) + "-" + n + name.substring(dot) : name + "-" + n;
        return recordTo.resolveSibling(renamed);
    }

    /** Completes {@code attempt}'s recording, noting the result in {@link #report()}. */
    void finish(Attempt attempt) throws InterruptedException {
        if (!attempt.isRecorded()) {
            return;
        }
        try {
            Optional<Recorder.Result> result = attempt.finish();
            synchronized (report) {
                String label = levels.get(attempt.levelNumber() - 1).label();
                report.add(result.map(r -> "recorded " + r.updates() + " updates of " + label
                        + " to " + r.file() + " (final state hash " + DoubleBits.hex64(r.finalHash()) + ")")
                        .orElse("nothing recorded for an attempt at " + label + ": it ended before its first update"));
            }
        } catch (IOException e) {
            synchronized (report) {
                failed = true;
                report.add("recording failed: " + e.getMessage());
            }
        }
    }

    /** One line per recorded attempt, in the order they ended. */
    public List<String> report() {
        synchronized (report) {
            return List.copyOf(report);
        }
    }

    /** True when writing some recording failed. */
    public boolean failed() {
        synchronized (report) {
            return failed;
        }
    }
}
