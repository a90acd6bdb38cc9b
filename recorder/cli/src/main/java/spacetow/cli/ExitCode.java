package spacetow.cli;

/** The CLI's exit codes, in one place; docs/errors.md lists them for users. */
public final class ExitCode {
    /** Success: the command did what was asked; for comparisons, no difference. */
    public static final int OK = 0;
    /** An internal error: a bug in the harness, not in the user's input. */
    public static final int INTERNAL = 1;
    /** Usage error or bad input (missing file, malformed data, bad option). */
    public static final int BAD_INPUT = 2;
    /** A divergence, a golden mismatch or a lossy recovery. */
    public static final int DIVERGED = 3;

    private ExitCode() {
    }
}
