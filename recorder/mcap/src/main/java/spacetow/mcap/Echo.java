package spacetow.mcap;

/**
 * Text from a file quoted in an error message, cut to {@link #MAX} characters: a message must stay
 * one readable line whatever the file holds (a topic can be megabytes long).
 */
final class Echo {
    static final int MAX = 100;

    private Echo() {
    }

    /** {@code text} in double quotes, cut to {@link #MAX} characters with its full length noted. */
    static String quote(String text) {
        String line = text.length() <= MAX ? text : text.substring(0, MAX);
        line = line.replace("\n", "\\n").replace("\r", "\\r");
        return text.length() <= MAX ? "\"" + line + "\"" : "\"" + line + "...\" (" + text.length() + " characters)";
    }
}
