package spacetow.cli;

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

    /** The files the command reads, which the report must not replace. */
    private List<Path> inputs = List.of();

    /** Fails before any work when the report could not be written, or would replace one of {@code inputs}. */
    void checkOutputs(List<Path> inputs) {
        this.inputs = List.copyOf(inputs);
        if (junit != null) {
            JUnitXml.checkOutput(junit, this.inputs);
        }
    }

    void writeJunit(String suite, List<JUnitXml.Case> cases) {
        if (junit != null) {
            JUnitXml.write(junit, inputs, suite, cases);
        }
    }
}
