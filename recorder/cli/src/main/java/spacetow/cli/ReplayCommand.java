package spacetow.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.util.List;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.function.Function;
import java.util.function.LongConsumer;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.trace.ReplayResult;
import spacetow.trace.ReplayStart;
import spacetow.trace.TraceStream;
import spacetow.trace.TraceUpdates;

/** {@code spacetow replay}: re-simulates a trace and reports the first divergence. */
@Command(name = "replay", mixinStandardHelpOptions = true,
        description = {"Re-simulate a trace from its own inputs, level and configuration and compare every recorded update,"
                + " by state hash, then by field.",
                "Exit 0 when it matches, 3 at the first divergence (update, body, field, expected and actual bits)."})
final class ReplayCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Mixin
    ReadLimitsMixin limits;

    @Parameters(index = "0", paramLabel = "FILE", description = "Trace (.mcap).")
    Path file;

    @Option(names = "--from", paramLabel = "UPDATE|TIME",
            description = "Compare from this update (600) or simulated time (12s, 250ms) on, resuming at the nearest"
                    + " keyframe at or before it.")
    String from;

    @Mixin
    ReportOptions reports;

    static final String SCHEMA = "spacetow.replay/1";

    @Override
    public Integer call() throws IOException {
        reports.checkOutputs(List.of(file));
        TimeArgument at = from == null ? null : TimeArgument.parse("--from", from);
        if (at == null) {
            // From the start the trace is walked one chunk at a time: memory does not grow with it.
            try (TraceStream trace = TraceFiles.stream(file, limits.readOptions())) {
                return report(trace, progress -> TraceFiles.replay(file, trace, trace.firstUpdate(), progress), false);
            }
        }
        // Resuming at a keyframe, the walk seeks through the indexes to its chunk: seeking costs what is replayed.
        try (ReplayStart start = TraceFiles.seek(file, limits.readOptions(), at::update)) {
            return report(start.trace(), progress -> TraceFiles.replay(file, start, progress),
                    start.keyframeNotRestorable());
        }
    }

    /**
     * Runs {@code replay} of {@code trace} and prints the result; returns the exit code.
     * {@code keyframesChecked}: it re-simulates from update 1 although keyframes precede its first
     * compared update, because they cannot be restored.
     */
    private int report(TraceUpdates trace, Function<LongConsumer, ReplayResult> replay, boolean keyframesChecked)
            throws IOException {
        long started = System.nanoTime();
        ReplayResult result;
        try (Progress progress = Progress.start(spec, "replaying " + file, trace.expectedUpdates(), "updates")) {
            result = replay.apply(progress::stepTo);
        }
        String resumed = resumed(trace, result, keyframesChecked);
        String what = trace.run().sourceId() + ", updates " + result.firstCompared() + ".." + trace.updates() + resumed;
        PrintWriter out = spec.commandLine().getOut();
        if (reports.json) {
            out.print(JsonText.object(g -> {
                g.writeStringField("schema", SCHEMA);
                TraceReports.replayFields(g, file, trace, result);
                g.writeStringField("resumed", resumed.replaceFirst("^, ", ""));
            }));
        } else if (result.matches()) {
            out.println(file + ": OK (" + what + ", " + result.statesCompared() + " states compared, no divergence)");
        } else {
            out.println(file + ": " + result.divergence().describe());
        }
        if (!reports.json && result.hashNote() != null) {
            out.println("note: " + file + ": " + result.hashNote());
        }
        out.flush();
        reports.writeJunit("replay", List.of(TraceReports.junitCase(file, result, seconds(started))));
        return result.matches() ? ExitCode.OK : ExitCode.DIVERGED;
    }

    private static double seconds(long started) {
        return (System.nanoTime() - started) / 1e9;
    }

    /** How the replay got to its first compared update. */
    private static String resumed(TraceUpdates trace, ReplayResult result, boolean keyframesChecked) {
        if (result.resumedFrom() > 0) {
            return ", resumed at keyframe " + result.resumedFrom() + " (" + result.updatesSimulated() + " updates simulated)";
        }
        if (trace.inputsPastEnd() > 0) {
            return ", cut short: " + trace.inputsPastEnd() + " inputs after the last recorded state not replayed";
        }
        if (result.firstCompared() > 1 && keyframesChecked) {
            return ", re-simulated from update 1 with keyframes checked (its keyframes hold no game session state)";
        }
        return "";
    }
}
