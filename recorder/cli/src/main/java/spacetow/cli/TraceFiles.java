package spacetow.cli;

import crappy.world.NonFiniteStateException;
import java.io.IOException;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.function.LongConsumer;
import spacetow.files.OutputFile;
import spacetow.files.OutputWriteException;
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
            throw new UserInputException(file + ": cannot read: " + OutputWriteException.reason(e), e);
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
            OutputFile out, Progress progress) {
        try {
            return Recorder.record(run, frames, updates, options, out, progress::stepTo);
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
}
