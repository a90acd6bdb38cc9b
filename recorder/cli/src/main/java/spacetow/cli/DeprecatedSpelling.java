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
}
