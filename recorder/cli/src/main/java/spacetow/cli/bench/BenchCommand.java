package spacetow.cli.bench;

import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/** {@code spacetow bench}: the engine's measurement commands; on its own it lists them. */
@Command(
        name = "bench",
        mixinStandardHelpOptions = true,
        description = "Measure the engine: the speed-versus-accuracy study, the standard comparison scenes"
                + " and stability at the extremes; fuzz the readers of user files.",
        subcommands = {
            BenchAccuracyCommand.class,
            BenchRecordCommand.class,
            BenchSceneCommand.class,
            BenchFrontierCommand.class,
            BenchUpdateCommand.class,
            BenchLongPlayCommand.class,
            ExtremesCommand.class,
            BenchFuzzCommand.class,
        })
public final class BenchCommand implements Runnable {
    @Spec
    CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }
}
