/**
 * {@code spacetow mcap ...}: info, doctor, cat, recover, conformance read|write and bench. Each
 * command is a {@code Callable<Integer>} returning an {@link spacetow.cli.ExitCode}; bad input is
 * a {@link spacetow.cli.UserInputException} (one line, exit 2); files are written through a
 * temporary file and renamed, so no half-written output is ever left.
 */
package spacetow.cli.mcap;
