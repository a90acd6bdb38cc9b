package spacetow.cli;

import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/** {@code spacetow trace}: operations on trace files as files (docs/trace-format.md). */
@Command(name = "trace", mixinStandardHelpOptions = true,
        description = "Operations on trace files: upgrade a format-1 trace to format 2, re-hash an older one.",
        subcommands = {TraceUpgradeCommand.class})
final class TraceCommand implements Runnable {
    @Spec
    CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }
}
