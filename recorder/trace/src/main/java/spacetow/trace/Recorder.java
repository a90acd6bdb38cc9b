package spacetow.trace;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.List;
import java.util.function.BooleanSupplier;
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
    }

    /** Never asks a recording to stop. */
    public static final BooleanSupplier NEVER = () -> false;

    /** Opens the stream a recording is written to (tests substitute a failing one). */
    interface Opener {
        OutputStream open(Path file) throws IOException;
    }

    /**
     * Records {@code run} for {@code updates} updates into {@code out}, atomically: the trace is
     * written to {@code out + ".partial"} and renamed when complete, so {@code out} is never half
     * written. After a kill, the .partial file holds every flushed chunk and can be recovered; after
     * a write failure (a full disk) it is kept for the same reason and a {@link TraceWriteException}
     * names it. Any other failure (bad input, a non-finite state) removes it.
     * Game runs take their frames from {@code frames}; scene runs ignore them.
     */
    public static Result record(RunInfo run, List<InputFrame> frames, long updates, RecordingOptions options, Path out)
            throws IOException {
        return record(run, frames, updates, options, out, NEVER);
    }

    /**
     * As above; {@code stop} is asked after every update, and once it says true the recording ends
     * there (that update's state is written whatever the state interval) and the file is completed
     * as a valid trace of the updates done: a SIGINT or SIGTERM handler sets it.
     */
    public static Result record(RunInfo run, List<InputFrame> frames, long updates, RecordingOptions options, Path out,
            BooleanSupplier stop) throws IOException {
        return record(run, frames, updates, options, out, Files::newOutputStream, stop);
    }

    static Result record(RunInfo run, List<InputFrame> frames, long updates, RecordingOptions options, Path out,
            Opener opener) throws IOException {
        return record(run, frames, updates, options, out, opener, NEVER);
    }

    private static Result record(RunInfo run, List<InputFrame> frames, long updates, RecordingOptions options, Path out,
            Opener opener, BooleanSupplier stop) throws IOException {
        Path partial = out.resolveSibling(out.getFileName() + ".partial");
        Simulation simulation = Simulations.build(run);
        long[] update = new long[1];
        long hash;
        try (OutputStream stream = opener.open(partial)) {
            hash = record(simulation, run, frames, updates, options, stream, update, stop);
        } catch (IOException e) {
            if (update[0] == 0 || !Files.exists(partial) || Files.size(partial) == 0) {
                Files.deleteIfExists(partial);
                throw e;
            }
            throw new TraceWriteException(partial, update[0], e);
        } catch (RuntimeException e) {
            Files.deleteIfExists(partial);
            throw e;
        }
        Files.move(partial, out, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
        return new Result(update[0], hash, out, update[0] < updates);
    }

    /** Drives {@code simulation} and writes the trace to {@code out}; returns the final state hash. */
    static long record(Simulation simulation, RunInfo run, List<InputFrame> frames, long updates,
            RecordingOptions options, OutputStream out) throws IOException {
        return record(simulation, run, frames, updates, options, out, new long[1], NEVER);
    }

    /**
     * As above, keeping the update being recorded in {@code current[0]} (0 while the file is
     * opened; the last update recorded once done) and ending early when {@code stop} says so.
     */
    private static long record(Simulation simulation, RunInfo run, List<InputFrame> frames, long updates,
            RecordingOptions options, OutputStream out, long[] current, BooleanSupplier stop) throws IOException {
        if (updates < 1) {
            throw new IllegalArgumentException("a recording needs at least 1 update but was asked for " + updates);
        }
        boolean game = run.kind().equals("game");
        try (TraceOutput writer = open(out, options, run)) {
            for (long k = 1; k <= updates; k++) {
                current[0] = k;
                InputFrame frame = game && k - 1 < frames.size() ? frames.get((int) (k - 1)) : InputFrame.NONE;
                List<? extends Record> events = simulation.step(frame);
                if (k == 1) {
                    writer.writeScene(run, simulation.snapshot(), simulation);
                }
                if (game) {
                    writer.writeInput(k, frame);
                }
                for (Record event : events) {
                    writer.writeEvent(k, event);
                }
                // A trace always ends with a state, so a stopped recording writes the last one too.
                boolean last = k == updates || stop.getAsBoolean();
                if (k % options.stateEvery() == 0 || last) {
                    writer.writeState(k, simulation.snapshot(), simulation.stateHash(), simulation);
                }
                if (options.keyframeEvery() > 0 && k % options.keyframeEvery() == 0) {
                    writer.writeKeyframe(k, simulation.captureWorld(), simulation.captureSession());
                }
                writer.endUpdate(k);
                if (last) {
                    break;
                }
            }
            writer.finish();
        }
        return simulation.stateHash();
    }

    private static TraceOutput open(OutputStream out, RecordingOptions options, RunInfo run) throws IOException {
        return options.formatVersion() == TraceFormat.VERSION_1 ? new JsonTraceWriter(out, options, run)
                : new ProtobufTraceWriter(out, options, run);
    }
}
