package spacetow.cli.bench;

import java.io.PrintWriter;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import spacetow.bench.UpdateBenchmark;
import spacetow.cli.ExitCode;
import spacetow.cli.UserInputException;

/**
 * {@code spacetow bench update}: the engine's steady-state cost per update on a 100-body connector
 * scene, for each integrator with collisions off and on: bytes allocated (target 0), wall-clock and
 * thread-CPU nanoseconds, and the final state hash (see {@link UpdateBenchmark}).
 */
@Command(name = "update", mixinStandardHelpOptions = true,
        description = "Bytes allocated and nanoseconds per update in steady state for a 100-body connector scene,"
                + " per integrator, collisions off and on.")
final class BenchUpdateCommand implements Callable<Integer> {
    @Option(names = "--warmup", paramLabel = "N", defaultValue = "1000",
            description = "Updates run before measuring (JIT warm-up). Default: ${DEFAULT-VALUE}.")
    int warmup;

    @Option(names = "--measured", paramLabel = "N", defaultValue = "500",
            description = "Updates measured. Default: ${DEFAULT-VALUE}.")
    int measured;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        if (warmup < 0) {
            throw new UserInputException("--warmup must be >= 0 updates but was " + warmup);
        }
        if (measured < 1) {
            throw new UserInputException("--measured must be >= 1 update but was " + measured);
        }
        PrintWriter out = spec.commandLine().getOut();
        UpdateBenchmark.report(out, warmup, measured);
        return ExitCode.OK;
    }
}
