package spacetow.cli;

import crappy.world.NonFiniteStateException;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.function.BooleanSupplier;
import java.util.function.LongConsumer;
import spacetow.input.FormatException;
import spacetow.input.InputFrame;
import spacetow.mcap.McapFormatException;
import spacetow.trace.ReplayResult;
import spacetow.trace.Recorder;
import spacetow.trace.RecordingOptions;
import spacetow.trace.Replayer;
import spacetow.trace.RunInfo;
import spacetow.trace.Trace;
import spacetow.trace.TraceFormatException;
import spacetow.trace.TraceReader;
import spacetow.trace.TraceWriteException;

/** File handling shared by the trace commands: each failure becomes one line naming the file. */
final class TraceFiles {
    private TraceFiles() {
    }

    /** Reads a trace, turning every way it can be unreadable into a {@link UserInputException}. */
    static Trace read(Path file) {
        if (Files.isDirectory(file)) {
            throw new UserInputException(file + " is a directory, expected a trace file");
        }
        try {
            return TraceReader.read(file);
        } catch (NoSuchFileException e) {
            throw new UserInputException(file + ": no such file");
        } catch (McapFormatException e) {
            throw new UserInputException(file + ": not a readable MCAP file: " + e.getMessage()
                    + " (if the recording was cut short, 'spacetow mcap recover' gets its intact part back)", e);
        } catch (TraceFormatException e) {
            throw new UserInputException(file + ": not a valid trace: " + e.getMessage(), e);
        } catch (FormatException e) {
            throw new UserInputException(file + ": the embedded level does not parse: " + e.getMessage(), e);
        } catch (IOException e) {
            throw new UserInputException(file + ": cannot read: " + reason(e), e);
        }
    }

    /**
     * Replays {@code trace}; a trace whose content only shows its damage during the replay (a
     * keyframe that does not fit, an embedded level that no longer parses) is bad input, not a
     * harness error.
     */
    static ReplayResult replay(Path file, Trace trace, long from, LongConsumer progress) {
        try {
            return new Replayer(trace).replay(from, progress);
        } catch (TraceFormatException e) {
            throw new UserInputException(file + ": not a valid trace: " + e.getMessage(), e);
        } catch (FormatException e) {
            throw new UserInputException(file + ": the embedded level does not parse: " + e.getMessage(), e);
        }
    }

    /** A text file's content, or a one-line error naming it and what it is for. */
    static String text(Path file, String what) {
        if (Files.isDirectory(file)) {
            throw new UserInputException(what + " " + file + " is a directory, expected a file");
        }
        try {
            return Files.readString(file, StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            throw new UserInputException(what + " " + file + ": no such file");
        } catch (CharacterCodingException e) {
            throw new UserInputException(what + " " + file + ": not UTF-8 text, expected a text file", e);
        } catch (IOException e) {
            throw new UserInputException(what + " " + file + ": cannot read: " + reason(e), e);
        }
    }

    /** Checks that {@code out} can be created: its directory exists and it is not a directory. */
    static void checkOutput(Path out) {
        Path parent = out.toAbsolutePath().getParent();
        if (parent != null && !Files.isDirectory(parent)) {
            throw new UserInputException("--out " + out + ": directory " + parent + " does not exist");
        }
        if (Files.isDirectory(out)) {
            throw new UserInputException("--out " + out + " is a directory, expected a file name");
        }
    }

    /**
     * Records {@code run} to {@code out}. A simulation that breaks down (a non-finite state) is bad
     * input naming the source file. A write that fails part-way (a full disk) is one line
     * that says where the chunks written so far are kept and how to get them back; a file that
     * cannot be created at all is one line naming it.
     */
    static Recorder.Result record(RunInfo run, List<InputFrame> frames, long updates, RecordingOptions options,
            Path out, BooleanSupplier stop) {
        try {
            return Recorder.record(run, frames, updates, options, out, stop);
        } catch (NonFiniteStateException e) {
            // The set-up (scene, configuration overrides) cannot be simulated: bad input, not a harness bug.
            throw new UserInputException("the simulation of " + run.sourceFile() + " broke down: " + e.getMessage(), e);
        } catch (TraceWriteException e) {
            throw new UserInputException(e.getMessage() + "; what was written before it is kept there: recover it with"
                    + " 'spacetow mcap recover " + e.partial() + " OUT.mcap'", e);
        } catch (IOException e) {
            throw new UserInputException("--out " + out + ": cannot write: " + reason(e), e);
        }
    }

    /**
     * Records {@code run} with SIGINT and SIGTERM turned into a stop request; returns the exit code.
     * A stopped recording prints one line with the updates kept, and exits 130 or 143.
     */
    static int recordStoppable(RunInfo run, List<InputFrame> frames, long updates, RecordingOptions options, Path out,
            PrintWriter printer) throws IOException {
        StopSignals signals = new StopSignals();
        Recorder.Result result = signals.during(stop -> record(run, frames, updates, options, out, stop));
        if (result.stopped()) {
            printer.println("stopped by " + signals.received() + ": kept " + result.updates() + " of " + updates
                    + " updates in " + out + " (a complete trace), final hash "
                    + spacetow.trace.DoubleBits.hex64(result.finalHash()));
            return signals.exitCode();
        }
        printer.println("recorded " + run.sourceId() + ": " + result.updates() + " updates ("
                + Durations.seconds(result.updates(), run.config().deltaT()) + " simulated), final hash "
                + spacetow.trace.DoubleBits.hex64(result.finalHash()) + " -> " + out);
        return ExitCode.OK;
    }

    /** The reason of an I/O failure without the exception's class name. */
    static String reason(IOException e) {
        if (e instanceof AccessDeniedException) {
            return "permission denied";
        }
        if (e instanceof FileSystemException f && f.getReason() != null) {
            return f.getReason();
        }
        return e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
    }
}
