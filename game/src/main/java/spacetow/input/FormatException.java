package spacetow.input;

/**
 * A mistake in a human-written file (an input script or a level), located by file, line and
 * column. The message reads {@code "level3.json:12:7: bodies[2].shape.radius must be > 0 but was
 * -0.5"} so that a user can jump straight to the mistake; the CLI prints it as its one error line.
 */
public final class FormatException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    private final String file;
    private final int line;
    private final int column;
    private final String detail;

    /**
     * @param file   the file's name as the user gave it
     * @param line   1-based line, or 0 when the mistake concerns the whole file
     * @param column 1-based column, or 0 when unknown
     * @param detail what is wrong: the value found and what was expected
     */
    public FormatException(String file, int line, int column, String detail) {
        super(format(file, line, column, detail));
        this.file = file;
        this.line = line;
        this.column = column;
        this.detail = detail;
    }

    private static String format(String file, int line, int column, String detail) {
        if (line <= 0) {
            return file + ": " + detail;
        }
        return column <= 0 ? file + ":" + line + ": " + detail : file + ":" + line + ":" + column + ": " + detail;
    }

    public String file() {
        return file;
    }

    public int line() {
        return line;
    }

    public int column() {
        return column;
    }

    /** The message without its location. */
    public String detail() {
        return detail;
    }
}
