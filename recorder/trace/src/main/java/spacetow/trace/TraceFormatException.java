package spacetow.trace;

/** A trace whose content does not follow docs/trace-format.md; the message names the record and field. */
public class TraceFormatException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public TraceFormatException(String message) {
        super(message);
    }

    public TraceFormatException(String message, Throwable cause) {
        super(message, cause);
    }
}
