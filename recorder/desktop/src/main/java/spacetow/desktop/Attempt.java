package spacetow.desktop;

import crappy.world.WorldConfig;
import java.io.IOException;
import java.util.List;
import java.util.Optional;
import spacetow.game.GameEvent;
import spacetow.game.GameSession;
import spacetow.input.InputFrame;
import spacetow.level.EngineDefs;
import spacetow.trace.LiveRecording;
import spacetow.trace.Recorder;
import spacetow.trace.RunInfo;

/**
 * One try at one level in the window: its game session and, when recording, the trace written as
 * it is played ({@link LiveRecording}), so that finishing it only completes the file.
 */
final class Attempt {
    private final int levelNumber;
    private final RunInfo run;
    private GameSession session;
    private LiveRecording recording;
    private final boolean assist;

    Attempt(int levelNumber, RunInfo run, GameSession session, LiveRecording recording, boolean assist) {
        this.levelNumber = levelNumber;
        this.run = run;
        this.session = session;
        this.recording = recording;
        this.assist = assist;
    }

    /** The run played (the level's text, configuration and seed), as a recording names it. */
    RunInfo run() {
        return run;
    }

    /**
     * From now on the attempt is recorded by {@code started}, a recording begun from this
     * attempt's current state, and plays its session. Simulation thread only.
     */
    void recordFromHere(LiveRecording started) {
        session = started.session();
        recording = started;
    }

    int levelNumber() {
        return levelNumber;
    }

    /** The session played; read only (stepped through {@link #step}). */
    GameSession session() {
        return session;
    }

    /** One update; recorded when recording. Simulation thread only. */
    List<GameEvent> step(InputFrame frame) {
        return recording == null ? session.step(frame) : recording.step(frame);
    }

    /** Wall time per update: the level's deltaT, so the game runs in real time. */
    long periodNanos() {
        WorldConfig config = EngineDefs.worldConfig(session.level().scene().world());
        return Math.round(config.deltaT() * 1e9);
    }

    /** The level's deltaT in seconds. */
    double deltaT() {
        return EngineDefs.worldConfig(session.level().scene().world()).deltaT();
    }

    /** The status line: where the recording goes and whether the flight assist is on; empty for neither. */
    String status() {
        String recorded = recording == null ? "" : "recording to " + recording.file().getFileName();
        if (!assist) {
            return recorded;
        }
        return recorded.isEmpty() ? "flight assist on" : recorded + "   flight assist on";
    }

    /** Completes the recording: empty when not recording or nothing was played. */
    Optional<Recorder.Result> finish() throws IOException, InterruptedException {
        return recording == null ? Optional.empty() : recording.finish();
    }

    /** The recording's file name (without directories), or empty when not recording. */
    String fileName() {
        return recording == null ? "" : recording.file().getFileName().toString();
    }

    boolean isRecorded() {
        return recording != null;
    }
}
