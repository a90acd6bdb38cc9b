package spacetow.cli.bench;

import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/** {@code spacetow bench}: what the engine costs and how accurate it is. */
@Command(
        name = "bench",
        mixinStandardHelpOptions = true,
        description = "Measure the engine: the speed-versus-accuracy study and the standard comparison scenes.",
        subcommands = {
            BenchAccuracyCommand.class,
            BenchSceneCommand.class
        })
public final class BenchCommand implements Runnable {
    @Spec
    CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }
}
