package spacetow.cli;

import picocli.CommandLine.Option;

/** {@code -f/--force}, the one way every writing command is told it may replace an existing output. */
public final class ForceOption {
    @Option(names = {"-f", "--force"}, description = "Replace an output that already exists (never an input, a"
            + " special file or a file another process is writing).")
    boolean force;

    public boolean force() {
        return force;
    }
}
