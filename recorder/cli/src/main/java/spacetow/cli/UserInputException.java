package spacetow.cli;

/**
 * Bad input from the user: a missing file, a malformed record, an option out of range. The CLI
 * prints its message as one line and exits with {@link ExitCode#BAD_INPUT}; no stack trace unless
 * {@code --verbose}.
 */
public class UserInputException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public UserInputException(String message) {
        super(message);
    }

    public UserInputException(String message, Throwable cause) {
        super(message, cause);
    }
}
