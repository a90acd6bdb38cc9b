package spacetow.cli;

import java.io.IOException;
import java.util.function.BooleanSupplier;
import sun.misc.Signal;
import sun.misc.SignalHandler;

/**
 * SIGINT and SIGTERM during a recording: instead of killing the JVM, they ask the recorder to
 * stop after the update it is in, so the file is finished as a complete, valid trace of the updates
 * done (docs/trace-format.md, crash safety). The command then exits 130 (SIGINT) or 143 (SIGTERM),
 * the shell's codes for those signals. Outside {@link #during} the JVM's own handling applies.
 */
final class StopSignals implements BooleanSupplier {
    static final int SIGINT_EXIT = 130;
    static final int SIGTERM_EXIT = 143;

    private volatile String received;

    /** A recording: it gets {@code stop}, which turns true once a signal came. */
    interface Recording<T> {
        T run(BooleanSupplier stop) throws IOException;
    }

    /** Runs {@code recording} with the two signals caught, restoring the previous handlers afterwards. */
    <T> T during(Recording<T> recording) throws IOException {
        SignalHandler handler = signal -> received = signal.getName();
        Signal interrupt = new Signal("INT");
        Signal terminate = new Signal("TERM");
        SignalHandler previousInt = Signal.handle(interrupt, handler);
        SignalHandler previousTerm = Signal.handle(terminate, handler);
        try {
            return recording.run(this);
        } finally {
            Signal.handle(interrupt, previousInt);
            Signal.handle(terminate, previousTerm);
        }
    }

    @Override
    public boolean getAsBoolean() {
        return received != null;
    }

    /** "SIGINT" or "SIGTERM", or null when none came. */
    String received() {
        return received == null ? null : "SIG" + received;
    }

    /** The exit code for the signal received. */
    int exitCode() {
        return "TERM".equals(received) ? SIGTERM_EXIT : SIGINT_EXIT;
    }
}
