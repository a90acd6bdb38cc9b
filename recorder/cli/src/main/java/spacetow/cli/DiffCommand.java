package spacetow.cli;

import java.io.IOException;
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
import spacetow.trace.TraceStream;
import spacetow.trace.diff.DiffHtml;
import spacetow.trace.diff.DiffJson;
import spacetow.trace.diff.DiffOptions;
import spacetow.trace.diff.DiffPlot;
import spacetow.trace.diff.DiffReport;
import spacetow.trace.diff.DiffText;
import spacetow.trace.diff.Tolerance;
import spacetow.trace.diff.TraceDiff;

/** {@code spacetow diff}: compares two traces and reports the first divergence and how the error grows. */
@Command(name = "diff", mixinStandardHelpOptions = true,
        description = {"Compare trace B (actual) against trace A (expected), telling the story first.",
                "First how each run ended, the events aligned, the first numeric divergence and per-body errors;",
                "then length, inputs, every field and keyframes. Exact (bitwise) unless --tolerance is given.",
                "Metadata differences are reported in their own section and count only with --strict-metadata.",
                "Exit 0 when the same, 3 when they differ, 2 on bad input (see docs/golden.md)."})
final class DiffCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Mixin
    ReadLimitsMixin limits;

    @Parameters(index = "0", paramLabel = "A", description = "Expected trace (.mcap).")
    Path expected;

    @Parameters(index = "1", paramLabel = "B", description = "Actual trace (.mcap).")
    Path actual;

    @Option(names = "--tolerance", paramLabel = "[GROUP=]ABS[:REL]",
            description = {"Tolerance mode: |b - a| <= ABS + REL*|a| for GROUP (position, angle, velocity,",
                    "angularVelocity, or all, the default). Repeatable; groups not named get 0."})
    List<String> tolerance;

    @Option(names = "--strict-metadata", description = "Metadata differences (seed, level, script, configuration) make the traces differ.")
    boolean strictMetadata;

    @Option(names = "--ignore", paramLabel = "FIELD", split = ",",
            description = "Leave these metadata fields out (a key such as seed, or a member such as world_config.iterations).")
    List<String> ignore;

    @Option(names = "--json", description = "Print the report as JSON (schema spacetow.diff/2, docs/golden.md).")
    boolean json;

    @Option(names = "--html", paramLabel = "DIR",
            description = "Also write a self-contained HTML report (story, event timeline, error plot) to DIR/index.html.")
    Path html;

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
        if (html != null) {
            HtmlReport.checkOutput(html);
        }
        // Both traces are walked side by side one chunk at a time: memory does not grow with them.
        try (OutputFile plotFile = plot == null ? null
                : Outputs.claim("--plot", plot, force.force(), List.of(expected, actual));
                TraceStream a = TraceFiles.stream(expected, limits.readOptions());
                TraceStream b = TraceFiles.stream(actual, limits.readOptions())) {
            DiffReport report = TraceFiles.walk(expected, () -> TraceDiff.compare(a, b,
                    DiffOptions.of(mode, strictMetadata, ignore), expected.toString(), actual.toString()));
            if (plotFile != null) {
                writePlot(report, plotFile);
            }
            PrintWriter out = spec.commandLine().getOut();
            out.print(json ? DiffJson.render(report) : DiffText.render(report));
            if (plot != null && !json) {
                out.println("plot: " + plot);
            }
            if (html != null) {
                Path index = HtmlReport.write("--html", html, "diff " + expected.getFileName() + " " + actual.getFileName(),
                        DiffHtml.section(report, "diff"));
                if (!json) {
                    out.println("html: " + index);
                }
            }
            out.flush();
            return report.same() ? ExitCode.OK : ExitCode.DIVERGED;
        }
    }

    private static void writePlot(DiffReport report, OutputFile file) {
        Outputs.writeInMemoryFirst("--plot", file, stream -> DiffPlot.write(report, stream));
    }
}
