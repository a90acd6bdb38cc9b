package spacetow.cli;

import picocli.CommandLine.Model.CommandSpec;

/** The one-line notice printed when an old spelling of an option is used; it keeps working for now. */
public final class DeprecatedSpelling {
    private DeprecatedSpelling() {
    }

    public static void notice(CommandSpec spec, String old, String current) {
        spec.commandLine().getErr().println("spacetow: note: " + old + " is deprecated and will be removed; use "
                + current);
    }

    /**
     * The value of an option given under its current spelling or, with the notice, under its old
     * one: {@code currentValue} when given, else {@code oldValue}; null when neither was.
     */
    public static <T> T either(CommandSpec spec, String old, String current, T currentValue, T oldValue) {
        if (oldValue == null) {
            return currentValue;
        }
        notice(spec, old, current);
        return currentValue == null ? oldValue : currentValue;
    }
}
