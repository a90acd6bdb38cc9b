package spacetow.trace;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.function.BooleanSupplier;
import java.util.function.LongConsumer;
import java.util.function.Supplier;
import spacetow.files.OutputFile;
import spacetow.game.GameEvent;
import spacetow.input.InputFrame;

/**
 * Runs a simulation and records it: per update, the input frame, the events, the state (every
 * {@code stateEvery} updates and always the last), a keyframe every {@code keyframeEvery}. Only
 * reads the simulation (snapshot, hash, captured state), so states are bit-identical with and
 * without recording.
 */
public final class Recorder {
    private Recorder() {
    }

    /**
     * What a recording produced.
     *
     * @param updates the updates in the trace: all that were asked for, or fewer when stopped
     * @param stopped true when a stop request ended the recording early (the trace is still complete)
     */
    public record Result(long updates, long finalHash, Path file, boolean stopped) {
        /** A recording that ran to the end. */
        public Result(long updates, long finalHash, Path file) {
            this(updates, finalHash, file, false);
        }
    }

    /** Never asks a recording to stop. */
    public static final BooleanSupplier NEVER = () -> false;

    /** Wraps the stream a recording is written to (tests substitute a failing one). */
    interface Opener {
        OutputStream open(OutputStream file) throws IOException;
    }

    /**
     * Records {@code run} for {@code updates} updates into {@code out}, replacing it if it exists;
     * as {@link #record(RunInfo, List, long, RecordingOptions, OutputFile)} with {@code out} claimed here.
     */
    public static Result record(RunInfo run, List<InputFrame> frames, long updates, RecordingOptions options, Path out)
            throws IOException {
        try (OutputFile file = OutputFile.claim(out, true, List.of())) {
            return record(run, frames, updates, options, file);
        }
    }

    /**
     * Records {@code run} for {@code updates} updates into the claimed {@code out}, atomically: the
     * trace is written to a unique {@code .partial} file beside it and renamed when complete (in
     * format 2 the writer's thread creates, syncs and renames it: {@link TraceCommit}), so
     * {@code out} is never half written. After a kill, the .partial file holds every flushed chunk
     * and can be recovered; after a write failure (a full disk) it is kept for the same reason and
     * a {@link TraceWriteException} names it. Any other failure (bad input, a non-finite state)
     * removes it. Game runs take their frames from {@code frames}; scene runs ignore them.
     */
    public static Result record(RunInfo run, List<InputFrame> frames, long updates, RecordingOptions options,
            OutputFile out) throws IOException {
        return record(run, frames, updates, options, out, k -> {
        });
    }

    /** As above; {@code progress} hears each update as it starts (display only: it cannot change the run). */
    public static Result record(RunInfo run, List<InputFrame> frames, long updates, RecordingOptions options,
            OutputFile out, LongConsumer progress) throws IOException {
        return record(run, frames, updates, options, out, progress, NEVER);
    }

    /**
     * As above; {@code stop} is asked after every update, and once it says true the recording ends
     * there (that update's state is written whatever the state interval) and the file is completed
     * as a valid trace of the updates done: a SIGINT or SIGTERM handler sets it.
     */
    public static Result record(RunInfo run, List<InputFrame> frames, long updates, RecordingOptions options,
            OutputFile out, LongConsumer progress, BooleanSupplier stop) throws IOException {
        return record(run, frames, updates, options, out, stream -> stream, progress, stop);
    }

    static Result record(RunInfo run, List<InputFrame> frames, long updates, RecordingOptions options, OutputFile out,
            Opener opener, LongConsumer progress) throws IOException {
        return record(run, frames, updates, options, out, opener, progress, NEVER);
    }

    private static Result record(RunInfo run, List<InputFrame> frames, long updates, RecordingOptions options,
            OutputFile out, Opener opener, LongConsumer progress, BooleanSupplier stop) throws IOException {
        return record(() -> Simulations.build(run), 0, run, frames, updates, options, out, opener, progress, stop);
    }

    /**
     * Records {@code branch}: its run continued from the parent's update with {@code frames}
     * (frame 0 drives the update after it), for {@code frames.size()} updates, into the claimed
     * {@code out}, as {@link #record(RunInfo, List, long, RecordingOptions, OutputFile, LongConsumer,
     * BooleanSupplier)} records a run from the start. The trace begins with a keyframe of the
     * parent's update; {@link Result#updates()} counts the updates after it.
     */
    public static Result record(Branch branch, List<InputFrame> frames, RecordingOptions options, OutputFile out,
            LongConsumer progress, BooleanSupplier stop) throws IOException {
        return record(branch::simulation, branch.at(), branch.run(), frames, frames.size(), options, out,
                stream -> stream, progress, stop);
    }

    private static Result record(Supplier<Simulation> build, long first, RunInfo run, List<InputFrame> frames,
            long updates, RecordingOptions options, OutputFile out, Opener opener, LongConsumer progress,
            BooleanSupplier stop) throws IOException {
        long[] update = new long[1];
        long hash;
        TraceCommit commit = new TraceCommit(out);
        try {
            out.recoverable();
            hash = record(build, first, run, frames, updates, options, () -> opener.open(out.open()), commit, k -> {
                update[0] = k - first;
                progress.accept(k);
            }, stop);
        } catch (IOException e) {
            Path partial = out.partial();
            if (update[0] == 0 || partial == null || !Files.exists(partial) || Files.size(partial) == 0) {
                throw e;
            }
            throw new TraceWriteException(out.keepPartial(), update[0], e);
        }
        commit.finish();
        return new Result(update[0], hash, out.target(), update[0] < updates);
    }

    /** Drives {@code simulation} and writes the trace to {@code out}; returns the final state hash. */
    static long record(Simulation simulation, RunInfo run, List<InputFrame> frames, long updates,
            RecordingOptions options, OutputStream out) throws IOException {
        return record(() -> simulation, 0, run, frames, updates, options, () -> out,
                BackgroundMcapWriter.Completion.NONE, k -> {
                }, NEVER);
    }

    /**
     * As above for {@code updates} updates after update {@code first} (0: from the start; else the
     * update the built simulation has been restored to, whose keyframe the trace starts with),
     * telling {@code current} the update about to be recorded and ending early when {@code stop}
     * says so; {@code completion} puts the completed file in place (on the writer's thread, in
     * format 2). Frame j of {@code frames} drives update first + 1 + j. The simulation is built
     * while the writer's thread opens {@code out} and writes the file's opening, which is in the
     * file before update 1; the writer closes {@code out}.
     */
    private static long record(Supplier<Simulation> build, long first, RunInfo run, List<InputFrame> frames,
            long updates, RecordingOptions options, TraceOutput.Target out, BackgroundMcapWriter.Completion completion,
            LongConsumer current, BooleanSupplier stop) throws IOException {
        if (updates < 1) {
            throw new IllegalArgumentException("a recording needs at least 1 update but was asked for " + updates);
        }
        boolean game = run.kind().equals("game");
        try (TraceOutput writer = open(out, options, run, completion)) {
            Simulation simulation = build.get();
            writer.awaitOpened();
            if (first > 0) {
                writer.writeScene(run, simulation.snapshot(), simulation);
                writer.writeKeyframe(first, simulation.captureWorld(), simulation.captureSession());
            }
            long end = first + updates;
            // The next updates due a state and a keyframe, counted up instead of two long divisions per update.
            long nextState = nextMultiple(first, options.stateEvery());
            long nextKeyframe = options.keyframeEvery() > 0 ? nextMultiple(first, options.keyframeEvery())
                    : Long.MAX_VALUE;
            for (long k = first + 1; k <= end; k++) {
                current.accept(k);
                long index = k - 1 - first;
                InputFrame frame = game && index < frames.size() ? frames.get((int) index) : InputFrame.NONE;
                List<GameEvent> events = simulation.step(frame);
                if (k == 1) {
                    writer.writeScene(run, k, simulation);
                }
                if (game) {
                    writer.writeInput(k, frame);
                }
                // By index: an iterator would be an object per update.
                for (int e = 0, n = events.size(); e < n; e++) {
                    writer.writeEvent(k, events.get(e));
                }
                // A trace always ends with a state, so a stopped recording writes the last one too.
                boolean last = k == end || stop.getAsBoolean();
                boolean stateDue = k == nextState;
                if (stateDue) {
                    nextState += options.stateEvery();
                }
                if (stateDue || last) {
                    writer.writeState(k, simulation.stateHash(), simulation);
                }
                if (options.contacts()) {
                    writer.writeContacts(k, simulation);
                }
                if (k == nextKeyframe) {
                    nextKeyframe += options.keyframeEvery();
                    writer.writeKeyframe(k, simulation.captureWorld(), simulation.captureSession());
                }
                writer.endUpdate(k);
                if (last) {
                    break;
                }
            }
            writer.finish();
            return simulation.stateHash();
        }
    }

    /** The least multiple of {@code every} after update {@code after}. */
    private static long nextMultiple(long after, int every) {
        return (after / every + 1) * every;
    }

    /** The writer of {@code options.formatVersion()} into {@code out}; the caller completes the file itself. */
    static TraceOutput open(OutputStream out, RecordingOptions options, RunInfo run) throws IOException {
        return open(() -> out, options, run, BackgroundMcapWriter.Completion.NONE);
    }

    /**
     * As above into the stream {@code out} opens: a format-2 writer opens it on its own thread and
     * calls {@code completion} there once the file is complete; a format-1 writer opens it here.
     */
    static TraceOutput open(TraceOutput.Target out, RecordingOptions options, RunInfo run,
            BackgroundMcapWriter.Completion completion) throws IOException {
        return options.formatVersion() == TraceFormat.VERSION_1 ? new JsonTraceWriter(out.open(), options, run)
                : new ProtobufTraceWriter(out, options, run, completion);
    }
}
