package spacetow.trace;

import crappy.world.WorldSnapshot;
import crappy.world.WorldState;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.atomic.AtomicLong;
import spacetow.game.GameEvent;
import spacetow.game.GameSession;
import spacetow.game.SessionState;
import spacetow.input.InputFrame;

/**
 * A game recorded while it is played, so that nothing is left to simulate when the player quits.
 * The caller steps the session through {@link #step} (on its own thread, as fast as the game
 * runs); each update's records (input, events, the immutable snapshot and hash, a captured
 * keyframe every {@code keyframeEvery}) are handed to a writer thread that serialises them through
 * the same {@link TraceOutput} as {@link Recorder}, so the file is the one {@code record} would
 * write from the same frames, except that the input script is not known when the file starts:
 * its {@code input_sha256} is empty.
 *
 * <p>The trace goes to {@code out + ".partial"}, flushed chunk by chunk on the writer's cadence,
 * and is renamed to {@code out} by {@link #finish}, so {@code out} is never half written and a
 * killed game leaves a partial file that {@code spacetow mcap recover} can rescue.
 *
 * <p>A recording may also start in the middle of play ({@link #startFrom}): the trace then begins
 * with a keyframe of the game's state, as a branched trace does ({@code record --from-trace}),
 * and its session is that keyframe restored, so the recording continues exactly as its replay will.
 */
public final class LiveRecording {
    /** One update's records, captured on the game's thread. */
    private record Update(long number, InputFrame frame, List<GameEvent> events, WorldSnapshot snapshot, long hash,
            WorldState keyframeWorld, Optional<SessionState> keyframeSession) {
    }

    private static final Update END = new Update(0, InputFrame.NONE, List.of(), null, 0, null, Optional.empty());

    private final RunInfo run;
    private final RecordingOptions options;
    private final Path out;
    private final Path partial;
    private final GameSimulation simulation;
    private final LinkedBlockingQueue<Update> queue = new LinkedBlockingQueue<>();
    private final AtomicLong written = new AtomicLong();
    private final Thread writerThread;
    private final OutputStream stream;
    private final TraceOutput writer;
    /** The update the recording started after: 0 from the start, else the keyframe it begins with. */
    private final long first;
    private long stepped;
    private volatile IOException failure;

    private LiveRecording(RunInfo run, RecordingOptions options, Path out, GameSession playing) throws IOException {
        this.run = run;
        this.options = options;
        this.out = out;
        this.partial = out.resolveSibling(out.getFileName() + ".partial");
        this.simulation = (GameSimulation) Simulations.build(run);
        this.first = playing == null ? 0 : playing.updates();
        this.stepped = first;
        written.set(first);
        this.stream = Files.newOutputStream(partial);
        TraceOutput opened;
        try {
            opened = Recorder.open(stream, options, run);
            opened.awaitOpened();
            if (playing != null) {
                continueFrom(playing, opened);
            }
        } catch (IOException | RuntimeException e) {
            stream.close();
            Files.deleteIfExists(partial);
            throw e;
        }
        this.writer = opened;
        this.writerThread = new Thread(this::drain, "spacetow-trace-writer");
        this.writerThread.setDaemon(true);
        this.writerThread.start();
    }

    /** Starts recording the game run {@code run} to {@code out}; the header is written before this returns. */
    public static LiveRecording start(RunInfo run, RecordingOptions options, Path out) throws IOException {
        if (!run.kind().equals("game")) {
            throw new IllegalArgumentException("run of " + run.sourceFile() + " is a plain scene, expected a game run");
        }
        return new LiveRecording(run, options, out, null);
    }

    /**
     * Starts recording {@code playing}, a session of the game run {@code run} that has already
     * made at least one update, from its current state: the trace starts with a keyframe of it and
     * its metadata names no parent file, only the update ({@link Parent} with an empty file name).
     * From here on step {@link #session()} through {@link #step}, not {@code playing}.
     */
    public static LiveRecording startFrom(RunInfo run, RecordingOptions options, Path out, GameSession playing)
            throws IOException {
        if (playing.updates() < 1) {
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

    /** Where the finished trace goes. */
    public Path file() {
        return out;
    }

    /** One update driven by {@code frame}; its records are queued for the writer. Returns the update's events. */
    public List<GameEvent> step(InputFrame frame) {
        GameSession session = simulation.session();
        List<GameEvent> events = session.step(frame);
        stepped++;
        boolean keyframe = options.keyframeEvery() > 0 && stepped % options.keyframeEvery() == 0;
        queue.add(new Update(stepped, frame, events, session.snapshot(), session.stateHash(),
                keyframe ? session.captureWorld() : null,
                keyframe ? Optional.of(session.captureSession()) : Optional.empty()));
        return events;
    }

    /** Updates recorded so far. */
    public long updates() {
        return stepped - first;
    }

    /** Updates stepped but not yet handed to the file; 0 once everything is written. Any thread. */
    public long unwritten() {
        return stepped - written.get();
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
        queue.add(END);
        writerThread.join();
        try (stream) {
            if (failure == null && stepped > first) {
                writer.finish();
            }
        } catch (IOException e) {
            failure = failure == null ? e : failure;
        }
        if (stepped == first) {
            Files.deleteIfExists(partial);
            return Optional.empty();
        }
        if (failure != null) {
            throw new TraceWriteException(partial, written.get() + 1, failure);
        }
        Files.move(partial, out, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
        return Optional.of(new Recorder.Result(stepped - first, simulation.session().stateHash(), out));
    }

    /** The writer thread: serialises queued updates in order until {@link #END}. */
    private void drain() {
        Update last = null;
        try {
            for (Update u = queue.take(); u != END; u = queue.take()) {
                if (failure == null) {
                    write(u);
                }
                last = u;
                written.set(u.number());
            }
            // The last update's state is always recorded, as Recorder records it.
            if (failure == null && last != null && last.number() % options.stateEvery() != 0) {
                writer.writeState(last.number(), last.snapshot(), last.hash(), simulation);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (IOException e) {
            failure = e;
        }
    }

    private void write(Update u) {
        try {
            long k = u.number();
            if (k == 1) {
                writer.writeScene(run, u.snapshot(), simulation);
            }
            writer.writeInput(k, u.frame());
            for (GameEvent event : u.events()) {
                writer.writeEvent(k, event);
            }
            if (k % options.stateEvery() == 0) {
                writer.writeState(k, u.snapshot(), u.hash(), simulation);
            }
            if (u.keyframeWorld() != null) {
                writer.writeKeyframe(k, u.keyframeWorld(), u.keyframeSession());
            }
            writer.endUpdate(k);
        } catch (IOException e) {
            failure = e;
        }
    }
}
