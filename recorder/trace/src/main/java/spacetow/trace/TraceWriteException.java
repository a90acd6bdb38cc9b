package spacetow.trace;

import java.io.IOException;
import java.nio.file.Path;
import spacetow.files.OutputWriteException;

/**
 * Writing a trace failed part-way (a full disk, a device gone): carries the update being recorded
 * and the partial file, which keeps every chunk written before the failure so that
 * {@code spacetow mcap recover} can get them back.
 */
public final class TraceWriteException extends IOException {
    private static final long serialVersionUID = 1L;

    private final transient Path partial;
    private final long update;

    TraceWriteException(Path partial, long update, IOException cause) {
        super("writing " + partial + " failed while recording update " + update + ": " + reason(cause), cause);
        this.partial = partial;
        this.update = update;
    }

    /** The file holding what was written before the failure. */
    public Path partial() {
        return partial;
    }

    /** The update being recorded when the write failed. */
    public long update() {
        return update;
    }

    private static String reason(IOException cause) {
        return OutputWriteException.reason(cause);
    }
}
