package spacetow.cli;

import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.files.OutputFile;
import spacetow.trace.Trace;
import spacetow.trace.diff.DiffJson;
import spacetow.trace.diff.DiffPlot;
import spacetow.trace.diff.DiffReport;
import spacetow.trace.diff.DiffText;
import spacetow.trace.diff.Tolerance;
import spacetow.trace.diff.TraceDiff;

/** {@code spacetow diff}: compares two traces and reports the first divergence and how the error grows. */
@Command(name = "diff", mixinStandardHelpOptions = true,
        description = {"Compare trace B (actual) against trace A (expected), bit for bit unless --tolerance is given.",
                "Compared: metadata, length, inputs, bodies, every field, events and keyframes.",
                "Exit 0 when the same, 3 when they differ, 2 on bad input (see docs/golden.md)."})
final class DiffCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "A", description = "Expected trace (.mcap).")
    Path expected;

    @Parameters(index = "1", paramLabel = "B", description = "Actual trace (.mcap).")
    Path actual;

    @Option(names = "--tolerance", paramLabel = "[GROUP=]ABS[:REL]",
            description = {"Tolerance mode: |b - a| <= ABS + REL*|a| for GROUP (position, angle, velocity,",
                    "angularVelocity, or all, the default). Repeatable; groups not named get 0."})
    List<String> tolerance;

    @Option(names = "--json", description = "Print the report as JSON (schema spacetow.diff/1, docs/golden.md).")
    boolean json;

    @Option(names = "--plot", paramLabel = "FILE.png", description = "Also draw the error against the update as a PNG.")
    Path plot;

    @Mixin
    ForceOption force;

    @Override
    public Integer call() throws IOException {
        Tolerance mode;
        try {
            mode = Tolerance.parse(tolerance);
        } catch (IllegalArgumentException e) {
            throw new UserInputException(e.getMessage(), e);
        }
        try (OutputFile plotFile = plot == null ? null
                : Outputs.claim("--plot", plot, force.force(), List.of(expected, actual))) {
            Trace a = TraceFiles.read(expected);
            Trace b = TraceFiles.read(actual);
            DiffReport report = TraceDiff.compare(a, b, mode, expected.toString(), actual.toString());
            if (plotFile != null) {
                writePlot(report, plotFile);
            }
            PrintWriter out = spec.commandLine().getOut();
            out.print(json ? DiffJson.render(report) : DiffText.render(report));
            if (plot != null && !json) {
                out.println("plot: " + plot);
            }
            out.flush();
            return report.same() ? ExitCode.OK : ExitCode.DIVERGED;
        }
    }

    private static void writePlot(DiffReport report, OutputFile file) {
        try {
            try (OutputStream stream = file.open()) {
                DiffPlot.write(report, stream);
            }
            file.commit();
        } catch (IOException e) {
            throw Outputs.writeFailed("--plot", file.target(), e);
        }
    }
}
