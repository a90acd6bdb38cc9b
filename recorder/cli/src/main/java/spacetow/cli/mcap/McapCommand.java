package spacetow.cli.mcap;

import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/** {@code spacetow mcap}: utilities for MCAP files. */
@Command(
        name = "mcap",
        mixinStandardHelpOptions = true,
        description = "Inspect, check, print, recover and benchmark MCAP files; run the MCAP conformance tests.",
        subcommands = {
            McapInfoCommand.class,
            McapDoctorCommand.class,
            McapCatCommand.class,
            McapRecoverCommand.class,
            McapConformanceCommand.class,
            McapBenchCommand.class
        })
public final class McapCommand implements Runnable {
    @Spec
    CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }
}
