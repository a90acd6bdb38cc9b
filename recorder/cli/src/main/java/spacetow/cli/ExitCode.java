package spacetow.cli;

/**
 * The CLI's exit codes, in one place (docs/cli.md#exit-codes). A process stopped by a signal
 * exits with the JVM's own codes, {@link #INTERRUPTED} and {@link #TERMINATED}, after saying what
 * it kept ({@link Interruption}).
 */
public final class ExitCode {
    /** Success: the command did what was asked; for comparisons, no difference. */
    public static final int OK = 0;
    /** An internal error: a bug in the harness, not in the user's input. */
    public static final int INTERNAL = 1;
    /** Usage error or bad input (missing file, malformed data, bad option). */
    public static final int BAD_INPUT = 2;
    /** A divergence, a golden mismatch or a lossy recovery. */
    public static final int DIVERGED = 3;
    /** Stopped by Ctrl-C (SIGINT): 128 + 2. */
    public static final int INTERRUPTED = 130;
    /** Stopped by SIGTERM: 128 + 15. */
    public static final int TERMINATED = 143;

    private ExitCode() {
    }
}
