package spacetow.desktop;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import spacetow.files.OutputFile;
import spacetow.files.OutputRefusedException;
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
 * Each recording claims its file as any output is claimed ({@link OutputFile}) and holds it for as
 * long as it is written: a file another process writes is refused, as is an existing later file
 * unless replacing was asked for; the attempt is then played unrecorded and the report says why.
 * The levels are the shipped ones and, after them, a level file when one was given
 * ({@link #withLevelFile}).
 */
public final class Attempts {
    private final long seed;
    private final Path recordTo;
    /** Whether a later attempt's file that exists is replaced (as the first was allowed to be). */
    private final boolean replace;
    /** The inputs no recording may replace (a level file). */
    private final List<Path> inputs;
    /** The first attempt's file, claimed before the window opened, until that attempt takes it. */
    private OutputFile firstClaim;
    /** Where F5 puts a recording started in the middle of play when no --record file was given. */
    private final Path midPlayFolder;
    private final List<PlayableLevel> levels = new ArrayList<>();
    /** The level file's name and text when one was given (the last of {@link #levels}), else null. */
    private String fileName;
    private String fileText;
    private final List<String> report = new ArrayList<>();
    private int recorded;
    private boolean failed;
    private boolean refused;

    private Attempts(long seed, Path recordTo, boolean replace, List<Path> inputs, Path midPlayFolder) {
        this.seed = seed;
        this.recordTo = recordTo;
        this.replace = replace;
        this.inputs = List.copyOf(inputs);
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
        return new Attempts(seed, null, false, List.of(), midPlayFolder);
    }

    /**
     * Attempts each recorded as a trace: the first to {@code file}, later ones beside it; each
     * claimed when its attempt starts, replacing an existing file.
     */
    public static Attempts recordedTo(Path file, long seed) {
        return new Attempts(seed, file, true, List.of(), file.toAbsolutePath().getParent());
    }

    /**
     * As above, the first attempt's file {@code first} claimed already (so that it is refused
     * before the window opens, and held from then on); later files replace an existing one only
     * with {@code replace}, and none is one of {@code inputs}. The first attempt takes the claim
     * over; the caller still closes it, which does nothing once taken.
     */
    public static Attempts recordedTo(OutputFile first, boolean replace, List<Path> inputs, long seed) {
        Attempts attempts = new Attempts(seed, first.target(), replace, inputs,
                first.target().toAbsolutePath().getParent());
        attempts.firstClaim = first;
        return attempts;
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
        OutputFile file;
        try {
            file = claim(recorded);
        } catch (OutputRefusedException e) {
            noteRefused(number, e);
            return new Attempt(number, run, TraceSessions.gameSession(run), null, assist);
        }
        LiveRecording recording = LiveRecording.start(run, RecordingOptions.defaults(), file);
        return new Attempt(number, run, recording.session(), recording, assist);
    }

    /** The claimed file of the {@code n}th recorded attempt: the first's was claimed already. */
    private OutputFile claim(int n) throws IOException {
        if (n == 1 && firstClaim != null) {
            OutputFile first = firstClaim;
            firstClaim = null;
            return first;
        }
        return OutputFile.claim(fileOf(n), replace, inputs);
    }

    /** An attempt whose file was refused is played unrecorded; the terminal and the report say why. */
    private void noteRefused(int number, OutputRefusedException e) {
        String line = "not recorded: an attempt at " + levels.get(number - 1).label() + ": " + e.getMessage();
        System.err.println("spacetow: " + line);
        synchronized (report) {
            refused = true;
            report.add(line);
        }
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
        OutputFile file = OutputFile.claim(midPlayFile(attempt.levelNumber(), playing.updates()), false, inputs);
        LiveRecording recording = playing.updates() == 0
                ? LiveRecording.start(attempt.run(), RecordingOptions.defaults(), file)
                : LiveRecording.startFrom(attempt.run(), RecordingOptions.defaults(), file, playing);
        attempt.recordFromHere(recording);
        return file.target();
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

    /** True when some attempt's file was refused (in use by another process, or existing), so it was not recorded. */
    public boolean refused() {
        synchronized (report) {
            return refused;
        }
    }
}
