package spacetow.trace;

import crappy.world.WorldSnapshot;
import crappy.world.WorldState;
import java.io.IOException;
import java.io.OutputStream;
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
 * the same {@link TraceWriter} as {@link Recorder}, so the file is the one {@code record} would
 * write from the same frames, except that the input script is not known when the file starts:
 * its {@code input_sha256} is empty.
 *
 * <p>The trace goes to {@code out + ".partial"}, flushed chunk by chunk on the writer's cadence,
 * and is renamed to {@code out} by {@link #finish}, so {@code out} is never half written and a
 * killed game leaves a partial file that {@code spacetow mcap recover} can rescue.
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
    private final TraceWriter writer;
    private long stepped;
    private volatile IOException failure;

    private LiveRecording(RunInfo run, RecordingOptions options, Path out) throws IOException {
        this.run = run;
        this.options = options;
        this.out = out;
        this.partial = out.resolveSibling(out.getFileName() + ".partial");
        this.simulation = (GameSimulation) Simulations.build(run);
        this.stream = Files.newOutputStream(partial);
        TraceWriter opened;
        try {
            opened = new TraceWriter(stream, options, run);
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
        return new LiveRecording(run, options, out);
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
        return stepped;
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
            if (failure == null && stepped > 0) {
                writer.finish();
            }
        } catch (IOException e) {
            failure = failure == null ? e : failure;
        }
        if (stepped == 0) {
            Files.deleteIfExists(partial);
            return Optional.empty();
        }
        if (failure != null) {
            throw new TraceWriteException(partial, written.get() + 1, failure);
        }
        Files.move(partial, out, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
        return Optional.of(new Recorder.Result(stepped, simulation.session().stateHash(), out));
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
