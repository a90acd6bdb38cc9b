package spacetow.golden;

/** A golden suite problem caused by its files or by how it was asked to run: the message says which and why. */
public final class GoldenException extends RuntimeException {
    public GoldenException(String message) {
        super(message);
    }

    public GoldenException(String message, Throwable cause) {
        super(message, cause);
    }
}
