package spacetow.cli;

import java.io.PrintWriter;
import picocli.CommandLine;
import spacetow.files.OutputFile;
import spacetow.files.SimulatedFullDisk;

/**
 * Entry point of the {@code spacetow} CLI. Only this class calls {@link System#exit}; everything
 * else returns an exit code, so tests can run commands in-process.
 */
public final class Main {
    /** The longest error line printed. */
    private static final int MAX_ERROR = 1000;

    private Main() {
    }

    /**
     * Set only by the tests of full-disk behaviour, which run the CLI in a child JVM: every output
     * then fails with "No space left on device" after this many bytes (spacetow.files.SimulatedFullDisk).
     */
    static final String FULL_DISK_PROPERTY = "spacetow.test.full-disk-after";

    public static void main(String[] args) {
        String fullDisk = System.getProperty(FULL_DISK_PROPERTY);
        if (fullDisk != null) {
            SimulatedFullDisk.after(Long.parseLong(fullDisk));
        }
        // Runs only when the process is stopped by a signal: a normal end removes it first. On a
        // terminal a progress bar may hold the line, so the report starts on a line of its own.
        Thread interrupted = new Thread(() -> System.err.println((Terminal.interactive() ? "\n" : "")
                + Interruption.report(OutputFile.abandonAll())));
        Runtime.getRuntime().addShutdownHook(interrupted);
        int code = run(new PrintWriter(System.out, true), new PrintWriter(System.err, true), args);
        Runtime.getRuntime().removeShutdownHook(interrupted);
        System.exit(code);
    }

    /** Runs one command line with the given streams and returns its exit code. */
    public static int run(PrintWriter out, PrintWriter err, String... args) {
        CommandLine commandLine = newCommandLine();
        commandLine.setOut(out);
        commandLine.setErr(err);
        return commandLine.execute(args);
    }

    /** The configured command tree: error handling and exit codes mapped in one place. */
    static CommandLine newCommandLine() {
        SpaceTowCommand root = new SpaceTowCommand();
        CommandLine commandLine = new CommandLine(root);
        commandLine.setCaseInsensitiveEnumValuesAllowed(true);
        // -V/--version prints the same on every command (each has the standard help options).
        everyCommand(commandLine, c -> {
            c.getCommandSpec().versionProvider(new VersionProvider());
            CommandExamples.addTo(c);
        });
        commandLine.setExitCodeExceptionMapper(Main::exitCodeFor);
        commandLine.setParameterExceptionHandler((ex, args) -> {
            // One line, like every other error: the problem, then where the usage is.
            ex.getCommandLine().getErr().println("spacetow: " + oneLine(ex.getMessage()) + " (see '"
                    + ex.getCommandLine().getCommandSpec().qualifiedName() + " --help')");
            return ExitCode.BAD_INPUT;
        });
        commandLine.setExecutionExceptionHandler((ex, cmd, parseResult) -> {
            boolean verbose = root.verbose;
            if (ex instanceof UserInputException) {
                cmd.getErr().println("spacetow: " + oneLine(ex.getMessage()));
            } else {
                cmd.getErr().println("spacetow: internal error: " + ex);
            }
            if (verbose) {
                ex.printStackTrace(cmd.getErr());
            }
            return exitCodeFor(ex);
        });
        return commandLine;
    }

    /**
     * The last guard on an error line: messages quote user content cut to {@link spacetow.input.Echo#MAX}
     * characters where they are made, and whatever still slips through is cut here, so no input
     * can make the error a flood.
     */
    static String oneLine(String message) {
        String line = String.valueOf(message).replace("\n", "\\n").replace("\r", "\\r");
        return line.length() <= MAX_ERROR ? line : line.substring(0, MAX_ERROR) + "... (" + line.length() + " characters)";
    }

    /** Applies {@code action} to {@code line} and every command below it, depth first, in declaration order. */
    static void everyCommand(CommandLine line, java.util.function.Consumer<CommandLine> action) {
        action.accept(line);
        for (CommandLine sub : line.getSubcommands().values()) {
            everyCommand(sub, action);
        }
    }

    private static int exitCodeFor(Throwable ex) {
        return ex instanceof UserInputException ? ExitCode.BAD_INPUT : ExitCode.INTERNAL;
    }
}
