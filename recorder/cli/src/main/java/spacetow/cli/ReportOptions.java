package spacetow.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import picocli.CommandLine.Option;

/** {@code --json} and {@code --junit FILE} of the commands that check traces (verify, golden verify, replay). */
final class ReportOptions {
    @Option(names = "--json", description = "Print the report as JSON instead of text (shapes in docs/golden.md).")
    boolean json;

    @Option(names = "--junit", paramLabel = "FILE",
            description = "Also write a JUnit XML report (one test case per trace) to FILE, atomically.")
    Path junit;

    /** Fails before any work when the report could not be written. */
    void checkOutputs() {
        if (junit != null) {
            JUnitXml.checkOutput(junit);
        }
    }

    void writeJunit(String suite, List<JUnitXml.Case> cases) throws IOException {
        if (junit != null) {
            JUnitXml.write(junit, suite, cases);
        }
    }
}
