package spacetow.cli;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import spacetow.files.ExclusiveLock;
import spacetow.files.OutputFile;
import spacetow.files.OutputRefusedException;
import spacetow.files.OutputWriteException;

/**
 * How every writing command claims its outputs (spacetow.files.OutputFile does the work): refused
 * outputs and failed writes become one line naming the option and the file, exit 2.
 */
public final class Outputs {
    private Outputs() {
    }

    /**
     * Claims {@code out}, named by {@code option} (null for a positional parameter), before any
     * work: replaced only with {@code force}, never when it is one of {@code inputs}.
     */
    public static OutputFile claim(String option, Path out, boolean force, List<Path> inputs) {
        if (OutputFile.isStandardOutput(out)) {
            throw new UserInputException(prefix(option) + "'-' (standard output) is not possible here, expected a file name");
        }
        try {
            return OutputFile.claim(out, force, inputs);
        } catch (OutputRefusedException e) {
            throw refused(option, e);
        } catch (IOException e) {
            throw writeFailed(option, out, e);
        }
    }

    /** As {@link #claim}, but {@code -} writes to standard output (for formats that can be streamed). */
    public static OutputFile claimOrStandardOutput(String option, Path out, boolean force, List<Path> inputs) {
        if (OutputFile.isStandardOutput(out)) {
            return OutputFile.standardOutput(System.out);
        }
        return claim(option, out, force, inputs);
    }

    /**
     * Locks the folder {@code dir} a command writes several files into, for its whole run, through
     * a hidden {@code .lock} file in it; refused while another process holds it.
     */
    public static ExclusiveLock lockDirectory(String option, Path dir) {
        try {
            return ExclusiveLock.acquire(dir.resolve(".lock"), dir.toString());
        } catch (OutputRefusedException e) {
            throw refused(option, e);
        } catch (IOException e) {
            throw writeFailed(option, dir, e);
        }
    }

    /**
     * Checks, before any work, that a report {@code file} written whole at the end
     * ({@link #replaceWhole}) can be: claimed and let go at once, so that a device, a FIFO, a
     * socket, an input or a file another process writes is refused now.
     */
    public static void checkReplaceable(String option, Path file, List<Path> inputs) {
        requireNotLink(option, file);
        release(claim(option, file, true, inputs), option, file);
    }

    /**
     * Writes {@code content} as the whole of the report {@code file}, replacing it: claimed as
     * {@link #claim} claims (never an input), written to a new temporary file and renamed.
     */
    public static void replaceWhole(String option, Path file, List<Path> inputs, byte[] content) {
        requireNotLink(option, file);
        OutputFile output = claim(option, file, true, inputs);
        try {
            writeInMemoryFirst(option, output, out -> out.write(content));
        } finally {
            release(output, option, file);
        }
    }

    /**
     * A report is replaced without -f/--force being asked for, so a symbolic link at its name
     * (planted there, perhaps) is refused rather than followed: the file it leads to was never
     * named by the user. An output that is replaced only with --force may be a link: the user
     * named it and asked.
     */
    private static void requireNotLink(String option, Path file) {
        if (Files.isSymbolicLink(file)) {
            throw new UserInputException(prefix(option) + file + " is a symbolic link; a report replaces its file"
                    + " whole and is never written through a link");
        }
    }

    private static void release(OutputFile output, String option, Path file) {
        try {
            output.close();
        } catch (IOException e) {
            throw writeFailed(option, file, e);
        }
    }

    /** Where a command's own report goes: standard error when the output itself is on standard output. */
    public static PrintWriter reportStream(OutputFile out, picocli.CommandLine commandLine) {
        return out.isStandardOutput() ? commandLine.getErr() : commandLine.getOut();
    }

    /** Something that writes a whole output to a stream. */
    public interface Content {
        void writeTo(OutputStream out) throws IOException;
    }

    /**
     * Makes {@code content} in memory, then writes it to {@code file} and commits it; a failed
     * write is {@link #writeFailed}. Encoders that wrap the stream's failure (ImageIO reports "I/O
     * error writing PNG file!" instead of the disk being full) thus never stand between the
     * operating system's reason and the user. For outputs small enough to hold whole (pictures).
     */
    public static void writeInMemoryFirst(String option, OutputFile file, Content content) {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try {
            content.writeTo(bytes);
        } catch (IOException e) {
            throw new UncheckedIOException("encoding " + file.target() + " in memory", e);
        }
        try {
            try (OutputStream stream = file.open()) {
                bytes.writeTo(stream);
            }
            file.commit();
        } catch (IOException e) {
            throw writeFailed(option, file.target(), e);
        }
    }

    /** A write that failed once the work had started: bad environment, one line, exit 2. */
    public static UserInputException writeFailed(String option, Path out, IOException e) {
        return new UserInputException(prefix(option) + out + ": cannot write: " + OutputWriteException.reason(e), e);
    }

    private static UserInputException refused(String option, OutputRefusedException e) {
        String advice = e.reason() == OutputRefusedException.Reason.EXISTS ? "; pass -f/--force to replace it" : "";
        return new UserInputException(prefix(option) + e.getMessage() + advice, e);
    }

    private static String prefix(String option) {
        return option == null ? "" : option + " ";
    }
}
