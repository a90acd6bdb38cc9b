package spacetow.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.trace.ReplayResult;
import spacetow.trace.Trace;

/** {@code spacetow replay}: re-simulates a trace and reports the first divergence. */
@Command(name = "replay", mixinStandardHelpOptions = true,
        description = {"Re-simulate a trace from its own inputs, level and configuration and compare every recorded update,"
                + " by state hash, then by field.",
                "Exit 0 when it matches, 3 at the first divergence (update, body, field, expected and actual bits)."})
final class ReplayCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "FILE", description = "Trace (.mcap).")
    Path file;

    @Option(names = "--from", paramLabel = "UPDATE|TIME",
            description = "Compare from this update (600) or simulated time (12s, 250ms) on, resuming at the nearest"
                    + " keyframe at or before it.")
    String from;

    @Override
    public Integer call() {
        Trace trace = TraceFiles.read(file);
        long start = from == null ? 1 : TimeArgument.parse("--from", from).update(trace.run().config().deltaT());
        if (start < 1 || start > trace.updates()) {
            throw new UserInputException("--from must be an update from 1 to " + trace.updates() + " but was " + start);
        }
        ReplayResult result;
        try (Progress progress = Progress.start(spec, "replaying " + file, trace.updates(), "updates")) {
            result = TraceFiles.replay(file, trace, start, progress::stepTo);
        }
        String what = trace.run().sourceId() + ", updates " + result.firstCompared() + ".." + trace.updates()
                + resumed(trace, result);
        if (result.matches()) {
            spec.commandLine().getOut().println(file + ": OK (" + what + ", " + result.statesCompared()
                    + " states compared, no divergence)");
            return ExitCode.OK;
        }
        spec.commandLine().getOut().println(file + ": " + result.divergence().describe());
        return ExitCode.DIVERGED;
    }

    /** How the replay got to its first compared update. */
    private static String resumed(Trace trace, ReplayResult result) {
        if (result.resumedFrom() > 0) {
            return ", resumed at keyframe " + result.resumedFrom() + " (" + result.updatesSimulated() + " updates simulated)";
        }
        if (trace.inputsPastEnd() > 0) {
            return ", cut short: " + trace.inputsPastEnd() + " inputs after the last recorded state not replayed";
        }
        if (result.firstCompared() > 1 && trace.keyframes().floorKey(result.firstCompared()) != null) {
            return ", re-simulated from update 1 with keyframes checked (its keyframes hold no game session state)";
        }
        return "";
    }
}
