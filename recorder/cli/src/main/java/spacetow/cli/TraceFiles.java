package spacetow.cli;

import crappy.world.NonFiniteStateException;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.function.BooleanSupplier;
import java.util.function.DoubleToLongFunction;
import java.util.function.LongConsumer;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.files.OutputFile;
import spacetow.files.OutputWriteException;
import spacetow.input.FormatException;
import spacetow.input.InputFrame;
import spacetow.mcap.McapFormatException;
import spacetow.mcap.ReadOptions;
import spacetow.trace.DoubleBits;
import spacetow.trace.ReplayResult;
import spacetow.trace.Recorder;
import spacetow.trace.RecordingOptions;
import spacetow.trace.ReplayStart;
import spacetow.trace.Replayer;
import spacetow.trace.RunInfo;
import spacetow.trace.Trace;
import spacetow.trace.TraceFormatException;
import spacetow.trace.TraceOverview;
import spacetow.trace.TraceReader;
import spacetow.trace.TraceStream;
import spacetow.trace.TraceUpdates;
import spacetow.trace.TraceWriteException;

/** File handling shared by the trace commands: each failure becomes one line naming the file. */
final class TraceFiles {
    /**
     * The largest scene or input script read: 60 MiB, room for a 100 000-body scene of 50 MB and
     * below the 64 MiB a trace record may be by default, so a trace carrying the scene as its
     * attachment replays without raising a limit (docs/scene-format.md#limits).
     */
    static final long MAX_TEXT_BYTES = 60L << 20;

    private TraceFiles() {
    }

    /** Reads a trace, turning every way it can be unreadable into a {@link UserInputException}. */
    static Trace read(Path file, ReadOptions limits) {
        return readWith(file, () -> TraceReader.read(file, limits));
    }

    /**
     * What a trace holds, counted one chunk at a time ({@link TraceReader#overview}), so memory does
     * not grow with the trace; every way it can be unreadable is a {@link UserInputException}.
     */
    static TraceOverview overview(Path file, ReadLimitsMixin limits) {
        return readWith(file, () -> TraceReader.overview(file, limits.readOptions()));
    }

    /**
     * {@code file} opened to be walked update by update ({@link TraceReader#stream}): its metadata
     * and scene are read and checked now, every way they can be unreadable a {@link UserInputException}.
     */
    static TraceStream stream(Path file, ReadOptions limits) {
        return readWith(file, () -> TraceReader.stream(file, limits));
    }

    /**
     * What {@code walking} gives while it walks traces opened by {@link #stream}: a trace that
     * cannot be read further on is one line naming that trace, any other failure one naming {@code file}.
     */
    static <T> T walk(Path file, TraceRead<T> walking) {
        return readWith(file, walking);
    }

    /**
     * What {@code reading} reads from {@code file}, every failure as one line naming the file (a
     * failure part-way through a walk names the trace it met, {@link TraceStream.ReadFailure}).
     */
    private static <T> T readWith(Path file, TraceRead<T> reading) {
        if (Files.isDirectory(file)) {
            throw new UserInputException(file + " is a directory, expected a trace file");
        }
        try {
            return reading.read();
        } catch (TraceStream.ReadFailure e) {
            return readWith(e.file(), () -> {
                e.rethrowCause();
                return null;
            });
        } catch (NoSuchFileException e) {
            throw new UserInputException(file + ": no such file");
        } catch (McapFormatException e) {
            String limit = ReadLimitsMixin.hint(e);
            throw new UserInputException(file + ": not a readable MCAP file: " + e.getMessage() + limit + (!limit.isEmpty() ? ""
                    : " (if the recording was cut short, 'spacetow mcap recover' gets its intact part back)"), e);
        } catch (TraceFormatException e) {
            throw new UserInputException(file + ": not a valid trace: " + e.getMessage(), e);
        } catch (FormatException e) {
            throw new UserInputException(file + ": the embedded level does not parse: " + e.getMessage(), e);
        } catch (IOException e) {
            throw new UserInputException(file + ": cannot read: " + OutputWriteException.reason(e), e);
        }
    }

    /**
     * {@code file} opened for a replay from the update {@code from} names ({@link ReplayStart}):
     * walked from the keyframe it resumes at, found through the file's indexes, or from the start
     * when none can be restored; a {@code from} outside the trace is a {@link UserInputException}.
     */
    static ReplayStart seek(Path file, ReadOptions limits, DoubleToLongFunction from) {
        try {
            return readWith(file, () -> ReplayStart.open(file, limits, from));
        } catch (IllegalArgumentException e) {
            throw new UserInputException(e.getMessage(), e);
        }
    }

    /** Replays {@code start}'s trace as {@link #replay(Path, TraceUpdates, long, LongConsumer)} does. */
    static ReplayResult replay(Path file, ReplayStart start, LongConsumer progress) {
        try {
            return readWith(file, () -> start.replay(progress));
        } catch (IllegalArgumentException e) {
            throw new UserInputException(e.getMessage(), e);
        }
    }

    /**
     * Replays {@code trace}, letting go of each update once compared ({@link Replayer#walking}); a
     * trace whose content only shows its damage during the replay (a keyframe that does not fit,
     * an embedded level that no longer parses, a chunk further on that does not read) is bad
     * input, not a harness error, as is a {@code from} outside the trace.
     */
    static ReplayResult replay(Path file, TraceUpdates trace, long from, LongConsumer progress) {
        try {
            return readWith(file, () -> Replayer.walking(trace).replay(from, progress));
        } catch (IllegalArgumentException e) {
            throw new UserInputException(e.getMessage(), e);
        }
    }

    /** A read of a trace file. */
    interface TraceRead<T> {
        T read() throws IOException;
    }

    /**
     * A text file's content, or a one-line error naming it and what it is for. Files over
     * {@link #MAX_TEXT_BYTES} are refused before they are read: a scene or script that large is
     * not one a person wrote, and reading it would take memory in proportion.
     */
    static String text(Path file, String what) {
        if (Files.isDirectory(file)) {
            throw new UserInputException(what + " " + file + " is a directory, expected a file");
        }
        try {
            long size = Files.size(file);
            if (size > MAX_TEXT_BYTES) {
                throw new UserInputException(what + " " + file + " is " + size + " bytes, more than the " + MAX_TEXT_BYTES
                        + " bytes (60 MiB) a scene or input script may be");
            }
            return Files.readString(file, StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            throw new UserInputException(what + " " + file + ": no such file");
        } catch (CharacterCodingException e) {
            throw new UserInputException(what + " " + file + ": not UTF-8 text, expected a text file", e);
        } catch (IOException e) {
            throw new UserInputException(what + " " + file + ": cannot read: " + OutputWriteException.reason(e), e);
        }
    }

    /**
     * Records {@code run} to the claimed {@code out}. A simulation that breaks down (a non-finite
     * state) is bad input naming the source file. A write that fails part-way (a full disk) is one
     * line that says where the chunks written so far are kept and how to get them back; a file
     * that cannot be written at all is one line naming it.
     */
    static Recorder.Result record(RunInfo run, List<InputFrame> frames, long updates, RecordingOptions options,
            OutputFile out, Progress progress, BooleanSupplier stop) {
        return record(run, out, (p, s) -> Recorder.record(run, frames, updates, options, out, p, s), progress, stop);
    }

    /** A recording that reports each update to a progress display and asks {@code stop} after each. */
    interface Recording {
        Recorder.Result record(LongConsumer progress, BooleanSupplier stop) throws IOException;
    }

    /** As above, for any {@code recording} of {@code run} into {@code out}. */
    private static Recorder.Result record(RunInfo run, OutputFile out, Recording recording, Progress progress,
            BooleanSupplier stop) {
        try {
            return recording.record(progress::stepTo, stop);
        } catch (NonFiniteStateException e) {
            // The set-up (scene, configuration overrides) cannot be simulated: bad input, not a harness bug.
            throw new UserInputException("the simulation of " + run.sourceFile() + " broke down: " + e.getMessage(), e);
        } catch (TraceWriteException e) {
            throw new UserInputException(e.getMessage() + "; what was written before it is kept there: recover it with"
                    + " 'spacetow mcap recover " + e.partial() + " OUT.mcap'", e);
        } catch (IOException e) {
            throw Outputs.writeFailed("--out", out.target(), e);
        }
    }

    /**
     * Records {@code run} to the claimed {@code file} ({@code out} as the user named it) with
     * SIGINT and SIGTERM turned into a stop request, showing progress; returns the exit code. A
     * stopped recording is still a complete trace of the updates done: it prints one line with the
     * updates kept and exits 130 or 143.
     */
    static int recordStoppable(CommandSpec spec, RunInfo run, List<InputFrame> frames, long updates,
            RecordingOptions options, OutputFile file, Path out) throws IOException {
        return recordStoppable(spec, run, updates, file, out,
                (p, s) -> Recorder.record(run, frames, updates, options, file, p, s));
    }

    /** As above, for any {@code recording} of {@code updates} updates of {@code run}. */
    static int recordStoppable(CommandSpec spec, RunInfo run, long updates, OutputFile file, Path out,
            Recording recording) throws IOException {
        StopSignals signals = new StopSignals();
        Recorder.Result result;
        try (Progress progress = Progress.start(spec, "recording " + out, updates, "updates")) {
            result = signals.during(stop -> record(run, file, recording, progress, stop));
        }
        PrintWriter report = Outputs.reportStream(file, spec.commandLine());
        if (!result.stopped()) {
            RecordingOptionsMixin.summary(report, run, result, out);
            return ExitCode.OK;
        }
        report.println("stopped by " + signals.received() + ": kept " + result.updates() + " of " + updates
                + " updates in " + out + " (a complete trace), final hash " + DoubleBits.hex64(result.finalHash()));
        report.flush();
        return signals.exitCode();
    }
}
