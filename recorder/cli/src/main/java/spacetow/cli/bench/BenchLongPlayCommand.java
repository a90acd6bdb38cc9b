package spacetow.cli.bench;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import spacetow.bench.LongPlayBenchmark;
import spacetow.cli.ExitCode;
import spacetow.cli.Progress;
import spacetow.cli.UserInputException;
import spacetow.files.OutputFile;
import spacetow.input.InputScript;
import spacetow.level.DebrisDef;
import spacetow.trace.Recorder;
import spacetow.trace.RecordingOptions;
import spacetow.trace.RunInfo;
import spacetow.trace.Runs;

/**
 * {@code spacetow bench long-play}: a long session of level 1 with a crash every few seconds,
 * printing the cost per update and the heap in use as play goes on (see {@link LongPlayBenchmark}),
 * then the size of a trace of the same play per simulated minute.
 */
@Command(name = "long-play", mixinStandardHelpOptions = true,
        description = "Cost per update and heap in use over a long simulated session of level 1 with periodic"
                + " crashes, and the trace bytes per simulated minute.")
final class BenchLongPlayCommand implements Callable<Integer> {
    @Option(names = "--minutes", paramLabel = "M", defaultValue = "60",
            description = "Simulated minutes of play. Default: ${DEFAULT-VALUE}.")
    double minutes;

    @Option(names = "--crash-every", paramLabel = "S", defaultValue = "10",
            description = "Simulated seconds between crashes, at least 5 (the fall takes about 3.4 s). Default: ${DEFAULT-VALUE}.")
    double crashEvery;

    @Option(names = "--report-every", paramLabel = "M", defaultValue = "5",
            description = "Simulated minutes between report lines. Default: ${DEFAULT-VALUE}.")
    double reportEvery;

    @Option(names = "--max-debris", paramLabel = "N",
            description = "Replace the level's debris bound (0 to " + DebrisDef.LARGEST_MAX_PIECES
                    + "); the largest keeps nearly all debris of an hour. Default: the level's own.")
    Integer maxDebris;

    @Option(names = "--debris-lifetime", paramLabel = "S",
            description = "Replace the level's debris lifetime, simulated seconds (> 0, at most "
                    + (long) DebrisDef.LONGEST_LIFETIME + "). Default: the level's own.")
    Double debrisLifetime;

    @Option(names = "--no-trace", description = "Skip recording the same play as a trace to measure its size.")
    boolean noTrace;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        LongPlayBenchmark.Settings settings = settings();
        PrintWriter out = spec.commandLine().getOut();
        long hash;
        try (Progress progress = Progress.start(spec, "long play", settings.updates(), "updates")) {
            hash = LongPlayBenchmark.report(out, settings, progress::stepTo);
        }
        if (!noTrace) {
            traceSize(out, settings, hash);
        }
        return ExitCode.OK;
    }

    private LongPlayBenchmark.Settings settings() {
        if (!(minutes > 0.0 && minutes <= 24 * 60)) {
            throw new UserInputException("--minutes must be > 0 and at most 1440 but was " + minutes);
        }
        if (!(crashEvery >= 5.0 && crashEvery <= 3600.0)) {
            throw new UserInputException("--crash-every must be from 5 to 3600 seconds but was " + crashEvery);
        }
        if (!(reportEvery >= 0.1 && reportEvery <= minutes)) {
            throw new UserInputException("--report-every must be from 0.1 to --minutes (" + minutes + ") but was "
                    + reportEvery);
        }
        if (maxDebris != null && (maxDebris < 0 || maxDebris > DebrisDef.LARGEST_MAX_PIECES)) {
            throw new UserInputException("--max-debris must be from 0 to " + DebrisDef.LARGEST_MAX_PIECES + " but was "
                    + maxDebris);
        }
        if (debrisLifetime != null && !(debrisLifetime > 0.0 && debrisLifetime <= DebrisDef.LONGEST_LIFETIME)) {
            throw new UserInputException("--debris-lifetime must be > 0 and at most " + (long) DebrisDef.LONGEST_LIFETIME
                    + " seconds but was " + debrisLifetime);
        }
        return new LongPlayBenchmark.Settings(minutes, crashEvery, reportEvery, maxDebris == null ? -1 : maxDebris,
                debrisLifetime == null ? Double.NaN : debrisLifetime);
    }

    /**
     * Records the same play as a trace with the default recording options into a private temporary
     * folder, prints its size per simulated minute, checks that it ended in the benchmark's state,
     * and deletes it.
     */
    private void traceSize(PrintWriter out, LongPlayBenchmark.Settings settings, long benchmarkHash) throws IOException {
        String script = LongPlayBenchmark.script(settings);
        InputScript frames = InputScript.parse("long-play.txt", script);
        RunInfo run = run(settings, script);
        Path folder = Files.createTempDirectory("spacetow-long-play");
        Path trace = folder.resolve("long-play.mcap");
        try {
            Recorder.Result result;
            try (Progress progress = Progress.start(spec, "recording the trace", frames.size(), "updates");
                    OutputFile file = OutputFile.claim(trace, false, List.of())) {
                result = Recorder.record(run, frames.frames(), frames.size(), RecordingOptions.defaults(), file,
                        progress::stepTo);
            }
            long bytes = Files.size(trace);
            out.printf(Locale.ROOT, "trace: %d bytes for %.1f simulated minutes, %.0f bytes per simulated minute"
                    + " (default recording options)%s%n", bytes, settings.minutes(), bytes / settings.minutes(),
                    result.finalHash() == benchmarkHash ? "" : "; its final state differs from the benchmark's");
            out.flush();
        } finally {
            Files.deleteIfExists(trace);
            Files.deleteIfExists(folder);
        }
    }

    /** Level 1 as shipped, or as a level file with the replaced debris rules, so that the trace holds them. */
    private RunInfo run(LongPlayBenchmark.Settings settings, String script) {
        if (maxDebris == null && debrisLifetime == null) {
            return Runs.level(1, "long-play.txt", script, Map.of(), 1L);
        }
        DebrisDef debris = settings.level().debris();
        return Runs.levelFile("level1-long-play.json", Runs.withDebris(1, debris.maxPieces(), debris.lifetime()),
                "long-play.txt", script, Map.of(), 1L);
    }
}
