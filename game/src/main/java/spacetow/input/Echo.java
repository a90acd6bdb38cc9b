package spacetow.input;

/**
 * Text from a user's file repeated in an error message, cut to {@link #MAX} characters: an error
 * is one readable line whatever the file holds (a name or a number can be megabytes long).
 */
public final class Echo {
    /** The most characters of user text an error repeats. */
    public static final int MAX = 100;

    private Echo() {
    }

    /** {@code text} in single quotes, cut as {@link #cut} does. */
    public static String quote(String text) {
        return "'" + cut(text) + "'";
    }

    /** {@code text} with line breaks shown as {@code \n}, cut to {@link #MAX} characters with its full length noted. */
    public static String cut(String text) {
        String shown = (text.length() <= MAX ? text : text.substring(0, MAX)).replace("\n", "\\n").replace("\r", "\\r");
        return text.length() <= MAX ? shown : shown + "... (" + text.length() + " characters)";
    }
}
