/**
 * The {@code spacetow} command line (picocli): {@link spacetow.cli.Main} maps errors and exit codes
 * ({@link spacetow.cli.ExitCode}) in one place; each command is a {@code Callable<Integer>} that
 * returns its exit code and reports bad input as a {@link spacetow.cli.UserInputException}, printed
 * as one line. Trace commands: record, sim, replay, verify, info (docs/trace-format.md); MCAP
 * utilities under {@code spacetow.cli.mcap}.
 */
package spacetow.cli;
