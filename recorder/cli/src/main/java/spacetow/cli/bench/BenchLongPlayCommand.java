package spacetow.cli.bench;

import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import spacetow.bench.LongPlayBenchmark;
import spacetow.cli.ExitCode;
import spacetow.cli.UserInputException;
import spacetow.level.DebrisDef;

/**
 * {@code spacetow bench long-play}: a long session of level 1 with a crash every few seconds,
 * printing the cost per update and the heap in use as play goes on (see {@link LongPlayBenchmark}).
 */
@Command(name = "long-play", mixinStandardHelpOptions = true,
        description = "Cost per update and heap in use over a long simulated session of level 1 with periodic crashes.")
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

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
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
        LongPlayBenchmark.report(spec.commandLine().getOut(), new LongPlayBenchmark.Settings(minutes, crashEvery,
                reportEvery, maxDebris == null ? -1 : maxDebris));
        return ExitCode.OK;
    }
}
