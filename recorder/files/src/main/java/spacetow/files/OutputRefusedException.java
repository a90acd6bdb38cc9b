package spacetow.files;

import java.io.IOException;
import java.nio.file.Path;

/**
 * An output that is not written, for a reason found before any work was done: the message names
 * the file and says why, in words fit for a user; {@link #reason()} lets a caller add advice (the
 * option that would allow it) without parsing the message.
 */
public final class OutputRefusedException extends IOException {
    private static final long serialVersionUID = 1L;

    /** Why an output is refused. */
    public enum Reason {
        /** The folder it would go in does not exist. */
        NO_DIRECTORY,
        /** It names a directory. */
        IS_DIRECTORY,
        /** It exists and is a device, a FIFO, a socket or a dangling link: never replaced. */
        NOT_REGULAR_FILE,
        /** It is the same file as one of the command's inputs: never replaced. */
        SAME_AS_INPUT,
        /** It exists and replacing it was not asked for. */
        EXISTS,
        /** It, or the folder it would go in, cannot be written. */
        NOT_WRITABLE,
        /** Another process is writing it. */
        IN_USE
    }

    private final transient Path file;
    private final Reason reason;

    OutputRefusedException(Path file, Reason reason, String message) {
        super(message);
        this.file = file;
        this.reason = reason;
    }

    /** The output as it was named. */
    public Path file() {
        return file;
    }

    public Reason reason() {
        return reason;
    }
}
