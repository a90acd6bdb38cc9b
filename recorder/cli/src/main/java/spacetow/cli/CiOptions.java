package spacetow.cli;

import java.util.Map;
import picocli.CommandLine.Option;
import spacetow.golden.Ci;
import spacetow.golden.GoldenException;
import spacetow.golden.GoldenUpdater;

/**
 * {@code --ci} / {@code --no-ci} of the golden commands: CI is on when the {@code CI} environment
 * variable is set to anything except empty, {@code 0} or {@code false}, unless one of these says
 * otherwise. In CI nothing is written to golden/.
 */
final class CiOptions {
    @Option(names = "--ci", negatable = true, description = {"Run as in CI (--ci) or not (--no-ci): in CI nothing is"
            + " written to golden/ and pending goldens fail. Default: on when CI is set and not empty, 0 or false."})
    Boolean ci;

    /** The process environment; tests replace it. */
    Map<String, String> environment = System.getenv();

    boolean on() {
        return Ci.on(ci, environment);
    }

    /** Refuses a command that would write to golden/ in CI, as bad input. */
    void refuse(String what) {
        try {
            GoldenUpdater.refuseUnderCi(ci, environment, what);
        } catch (GoldenException e) {
            throw new UserInputException(e.getMessage(), e);
        }
    }
}
