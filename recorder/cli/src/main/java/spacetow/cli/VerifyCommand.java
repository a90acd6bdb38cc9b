package spacetow.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.trace.ReplayResult;
import spacetow.trace.TraceStream;

/** {@code spacetow verify}: replays many traces and prints a summary table. */
@Command(name = "verify", mixinStandardHelpOptions = true,
        description = {"Replay every given trace and print a summary table (progress on a terminal only).",
                "Exit 0 when all match, 3 when any diverged, otherwise 2 when any could not be read."})
final class VerifyCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Mixin
    ReadLimitsMixin limits;

    @Parameters(arity = "1..*", paramLabel = "FILE", description = "Traces (.mcap).")
    List<Path> files;

    @Mixin
    ReportOptions reports;

    static final String SCHEMA = "spacetow.verify/1";

    private record Row(String file, String level, String updates, String result) {
    }

    @Override
    public Integer call() throws IOException {
        reports.checkOutputs(files);
        List<JsonText.Fields> json = new ArrayList<>();
        List<JUnitXml.Case> cases = new ArrayList<>();
        List<Row> rows = new ArrayList<>();
        List<String> notes = new ArrayList<>();
        boolean diverged = false;
        boolean unreadable = false;
        for (int i = 0; i < files.size(); i++) {
            Path file = files.get(i);
            long started = System.nanoTime();
            // Each trace is walked one chunk at a time and closed before the next is opened.
            try (TraceStream trace = TraceFiles.stream(file, limits.readOptions())) {
                ReplayResult result;
                try (Progress progress = Progress.start(spec, "verifying " + (i + 1) + "/" + files.size() + " " + file,
                        trace.expectedUpdates(), "updates")) {
                    result = TraceFiles.replay(file, trace, trace.firstUpdate(), progress::stepTo);
                }
                diverged |= !result.matches();
                if (result.hashNote() != null) {
                    notes.add("note: " + file + ": " + result.hashNote());
                }
                rows.add(new Row(file.toString(), trace.run().sourceId(), TraceReports.updates(trace),
                        result.matches() ? "ok" : "DIVERGED: " + result.divergence().describe()));
                json.add(g -> TraceReports.replayFields(g, file, trace, result));
                cases.add(TraceReports.junitCase(file, result, (System.nanoTime() - started) / 1e9));
            } catch (UserInputException e) {
                unreadable = true;
                rows.add(new Row(file.toString(), "-", "-", "UNREADABLE: " + e.getMessage()));
                json.add(g -> {
                    g.writeStringField("file", file.toString());
                    g.writeStringField("status", "unreadable");
                    g.writeStringField("error", e.getMessage());
                });
                cases.add(new JUnitXml.Case(file.toString(), "verify", (System.nanoTime() - started) / 1e9,
                        "UNREADABLE: " + e.getMessage(), e.getMessage(), true));
            }
        }
        if (reports.json) {
            printJson(spec.commandLine().getOut(), rows, json);
        } else {
            print(spec.commandLine().getOut(), rows);
            notes.forEach(spec.commandLine().getOut()::println);
            spec.commandLine().getOut().flush();
        }
        reports.writeJunit("verify", cases);
        return diverged ? ExitCode.DIVERGED : unreadable ? ExitCode.BAD_INPUT : ExitCode.OK;
    }

    /** {"schema", "ok", "total", "traces": [each trace as replay --json writes it, less its schema]}. */
    private static void printJson(PrintWriter out, List<Row> rows, List<JsonText.Fields> traces) {
        out.print(JsonText.object(g -> {
            g.writeStringField("schema", SCHEMA);
            g.writeNumberField("ok", rows.stream().filter(r -> r.result().equals("ok")).count());
            g.writeNumberField("total", rows.size());
            g.writeArrayFieldStart("traces");
            for (JsonText.Fields trace : traces) {
                g.writeStartObject();
                trace.write(g);
                g.writeEndObject();
            }
            g.writeEndArray();
        }));
        out.flush();
    }

    private static void print(PrintWriter out, List<Row> rows) {
        int fileWidth = "FILE".length();
        int levelWidth = "LEVEL".length();
        int updatesWidth = "UPDATES".length();
        for (Row r : rows) {
            fileWidth = Math.max(fileWidth, r.file().length());
            levelWidth = Math.max(levelWidth, r.level().length());
            updatesWidth = Math.max(updatesWidth, r.updates().length());
        }
        String format = "%-" + fileWidth + "s  %-" + levelWidth + "s  %" + updatesWidth + "s  %s%n";
        out.printf(Locale.ROOT, format, "FILE", "LEVEL", "UPDATES", "RESULT");
        int ok = 0;
        for (Row r : rows) {
            out.printf(Locale.ROOT, format, r.file(), r.level(), r.updates(), r.result());
            ok += r.result().equals("ok") ? 1 : 0;
        }
        out.printf(Locale.ROOT, "%d of %d traces ok%n", ok, rows.size());
        out.flush();
    }
}
