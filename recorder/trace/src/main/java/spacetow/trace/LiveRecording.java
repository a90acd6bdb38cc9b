package spacetow.trace;

import crappy.world.WorldState;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import spacetow.files.OutputFile;
import spacetow.game.GameEvent;
import spacetow.game.GameSession;
import spacetow.game.SessionState;
import spacetow.input.InputFrame;

/**
 * A game recorded while it is played, so that nothing is left to simulate when the player quits.
 * The caller steps the session through {@link #step} (on its own thread, as fast as the game
 * runs); each update's records (input, events, state, a keyframe every {@code keyframeEvery}) are
 * encoded as it is stepped, from the session itself, through the same {@link TraceOutput} as
 * {@link Recorder}, whose writer thread compresses and writes them, so the file is the one
 * {@code record} would write from the same frames, except that the input script is not known when
 * the file starts: its {@code input_sha256} is empty. Nothing is allocated per update beyond what
 * the game allocates and the encoded messages (no snapshot, no queued record): the encoded bytes
 * wait in the trace writer's ring, and the game waits only if the writer falls a whole ring behind.
 *
 * <p>The trace is an output like any command's ({@link OutputFile}): claimed and locked before the
 * recording starts and for as long as it is written, so a second writer of the same name (another
 * game, a {@code record}) is refused; written to {@code OUT.<unique>.partial} beside it, created
 * new and never through a link planted at that name, flushed chunk by chunk on the writer's
 * cadence; synced and renamed to the output by {@link #finish}, so the output is never half
 * written and a killed game leaves a partial file that {@code spacetow mcap recover} can rescue.
 *
 * <p>A recording may also start in the middle of play ({@link #startFrom}): the trace then begins
 * with a keyframe of the game's state, as a branched trace does ({@code record --from-trace}),
 * and its session is that keyframe restored, so the recording continues exactly as its replay will.
 */
public final class LiveRecording {
    private final RunInfo run;
    private final RecordingOptions options;
    private final OutputFile out;
    private final GameSimulation simulation;
    private final OutputStream stream;
    private final TraceOutput writer;
    /** The update the recording started after: 0 from the start, else the keyframe it begins with. */
    private final long first;
    private volatile long stepped;
    /** The update whose records could not be written, once one could not. */
    private long failedAt;
    private volatile IOException failure;

    /** Takes {@code out} over: it is closed (its lock released) when the recording ends or fails to start. */
    private LiveRecording(RunInfo run, RecordingOptions options, OutputFile out, GameSession playing) throws IOException {
        this.run = run;
        this.options = options;
        this.out = out;
        this.first = playing == null ? 0 : playing.updates();
        this.stepped = first;
        TraceOutput opened;
        try {
            this.simulation = (GameSimulation) Simulations.build(run);
            this.stream = out.open();
            // What reached the disk is kept if the process is stopped: its complete chunks can be recovered.
            out.recoverable();
            opened = Recorder.open(stream, options, run);
            opened.awaitOpened();
            if (playing != null) {
                continueFrom(playing, opened);
            }
        } catch (IOException | RuntimeException e) {
            try {
                out.close();
            } catch (IOException notRemoved) {
                e.addSuppressed(notRemoved);
            }
            throw e;
        }
        this.writer = opened;
    }

    /**
     * Starts recording the game run {@code run} to {@code out}, claimed here as any output is
     * (an existing file is replaced; one another process writes is refused); the header is
     * written before this returns.
     */
    public static LiveRecording start(RunInfo run, RecordingOptions options, Path out) throws IOException {
        return start(run, options, OutputFile.claim(out, true, List.of()));
    }

    /**
     * Starts recording the game run {@code run} to the claimed {@code out}, which the recording
     * takes over and releases when it ends; the header is written before this returns.
     */
    public static LiveRecording start(RunInfo run, RecordingOptions options, OutputFile out) throws IOException {
        if (!run.kind().equals("game")) {
            out.close();
            throw new IllegalArgumentException("run of " + run.sourceFile() + " is a plain scene, expected a game run");
        }
        return new LiveRecording(run, options, out, null);
    }

    /**
     * Starts recording {@code playing}, a session of the game run {@code run} that has already
     * made at least one update, from its current state: the trace starts with a keyframe of it and
     * its metadata names no parent file, only the update ({@link Parent} with an empty file name).
     * From here on step {@link #session()} through {@link #step}, not {@code playing}. The claimed
     * {@code out} is taken over as by {@link #start(RunInfo, RecordingOptions, OutputFile)}.
     */
    public static LiveRecording startFrom(RunInfo run, RecordingOptions options, OutputFile out, GameSession playing)
            throws IOException {
        if (playing.updates() < 1) {
            out.close();
            throw new IllegalArgumentException("a recording from the current state needs a session that has made an"
                    + " update; start one from the beginning instead");
        }
        RunInfo continued = run.branchedFrom(new Parent("", "", playing.updates(), playing.stateHash()), run.inputSource(), run.inputSha256());
        return new LiveRecording(continued, options, out, playing);
    }

    /**
     * Restores this recording's session from {@code playing}'s state through the keyframe it
     * writes (so exactly as a replay restores it), and writes the scene and that keyframe.
     */
    private void continueFrom(GameSession playing, TraceOutput opened) throws IOException {
        WorldState world = playing.captureWorld();
        SessionState state = playing.captureSession();
        TraceJson.Buffer json = new TraceJson.Buffer();
        String text = "{\"world\":" + new String(json.write(g -> KeyframeCodec.write(g, world)), StandardCharsets.UTF_8)
                + ",\"session\":" + new String(json.write(g -> SessionCodec.write(g, state)), StandardCharsets.UTF_8) + "}";
        simulation.restore(TraceJson.parse(text.getBytes(StandardCharsets.UTF_8), "the state at update " + first),
                "the state at update " + first);
        opened.writeScene(run, simulation.snapshot(), simulation);
        opened.writeKeyframe(first, simulation.captureWorld(), simulation.captureSession());
    }

    /** The session being recorded, built as the replayer builds it. Read it; step it only through {@link #step}. */
    public GameSession session() {
        return simulation.session();
    }

    /** Where the finished trace goes, as it was named. */
    public Path file() {
        return out.target();
    }

    /** One update driven by {@code frame}; its records are encoded for the writer. Returns the update's events. */
    public List<GameEvent> step(InputFrame frame) {
        GameSession session = simulation.session();
        List<GameEvent> events = session.step(frame);
        long k = stepped + 1;
        if (failure == null) {
            write(k, frame, events);
        }
        stepped = k;
        return events;
    }

    /** Updates recorded so far. */
    public long updates() {
        return stepped - first;
    }

    /** The write failure that stopped the writer, or null. Any thread. */
    public IOException failure() {
        return failure;
    }

    /**
     * Writes what is still queued, completes the file and renames it to {@link #file()}. With no
     * update recorded, nothing is kept and the result is empty. A write failure keeps the partial
     * file and raises a {@link TraceWriteException} naming it. Call once, from the stepping thread.
     */
    public Optional<Recorder.Result> finish() throws IOException, InterruptedException {
        try (out) {
            try (stream) {
                if (failure == null && stepped > first) {
                    // The last update's state is always recorded, as Recorder records it.
                    if (stepped % options.stateEvery() != 0) {
                        writer.writeState(stepped, simulation.stateHash(), simulation);
                    }
                    writer.finish();
                }
            } catch (IOException e) {
                failure = failure == null ? e : failure;
            }
            if (stepped == first) {
                return Optional.empty();
            }
            if (failure != null) {
                throw new TraceWriteException(out.keepPartial(), failedAt, failure);
            }
            // Synced before the rename, so the name never leads to a file the disk does not hold.
            out.commit();
            return Optional.of(new Recorder.Result(stepped - first, simulation.session().stateHash(), out.target()));
        }
    }

    /** Encodes update {@code k}'s records from the session that has just done it. */
    private void write(long k, InputFrame frame, List<GameEvent> events) {
        try {
            if (k == 1) {
                writer.writeScene(run, simulation.snapshot(), simulation);
            }
            writer.writeInput(k, frame);
            for (GameEvent event : events) {
                writer.writeEvent(k, event);
            }
            if (k % options.stateEvery() == 0) {
                writer.writeState(k, simulation.stateHash(), simulation);
            }
            if (options.keyframeEvery() > 0 && k % options.keyframeEvery() == 0) {
                writer.writeKeyframe(k, simulation.captureWorld(), simulation.captureSession());
            }
            writer.endUpdate(k);
        } catch (IOException e) {
            failedAt = k;
            failure = e;
        }
    }
}
