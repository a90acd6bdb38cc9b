package spacetow.files;

import java.io.IOException;
import java.nio.file.FileSystemException;
import java.nio.file.Path;

/**
 * Writing an output failed once the work had started (a full disk, a device gone, a quota): bad
 * environment, not a bug. The message names the output and the operating system's reason; the
 * output itself was not touched.
 */
public final class OutputWriteException extends IOException {
    private static final long serialVersionUID = 1L;

    private final transient Path file;

    OutputWriteException(Path file, IOException cause) {
        super(file + ": cannot write: " + reason(cause), cause);
        this.file = file;
    }

    /** The output as it was named. */
    public Path file() {
        return file;
    }

    /** The operating system's reason for an I/O failure, without Java's class names. */
    public static String reason(IOException e) {
        if (e instanceof OutputWriteException w) {
            return reason((IOException) w.getCause());
        }
        if (e instanceof java.nio.file.AccessDeniedException) {
            return "permission denied";
        }
        if (e instanceof FileSystemException f && f.getReason() != null) {
            return f.getReason();
        }
        return e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
    }
}
