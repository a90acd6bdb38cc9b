package spacetow.cli;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.function.LongConsumer;
import spacetow.input.FormatException;
import spacetow.mcap.McapFormatException;
import spacetow.trace.ReplayResult;
import spacetow.trace.Replayer;
import spacetow.trace.Trace;
import spacetow.trace.TraceFormatException;
import spacetow.trace.TraceReader;

/** File handling shared by the trace commands: each failure becomes one line naming the file. */
final class TraceFiles {
    private TraceFiles() {
    }

    /** Reads a trace, turning every way it can be unreadable into a {@link UserInputException}. */
    static Trace read(Path file) {
        try {
            return TraceReader.read(file);
        } catch (NoSuchFileException e) {
            throw new UserInputException(file + ": no such file");
        } catch (McapFormatException e) {
            throw new UserInputException(file + ": not a readable MCAP file: " + e.getMessage(), e);
        } catch (TraceFormatException e) {
            throw new UserInputException(file + ": not a valid trace: " + e.getMessage(), e);
        } catch (FormatException e) {
            throw new UserInputException(file + ": the embedded level does not parse: " + e.getMessage(), e);
        } catch (IOException e) {
            throw new UserInputException(file + ": cannot read: " + e.getMessage(), e);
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
        try {
            return Files.readString(file, StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            throw new UserInputException(what + " " + file + ": no such file");
        } catch (IOException e) {
            throw new UserInputException(what + " " + file + ": cannot read: " + e.getMessage(), e);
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
}
