package spacetow.cli;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** The root {@code spacetow} command; every tool of the harness is a subcommand of it. */
@Command(
        name = "spacetow",
        mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = "Deterministic replay and regression harness for the SpaceTow game and the CRAPPY engine.",
        subcommands = {
                RecordCommand.class,
                ReplayCommand.class,
                VerifyCommand.class,
                InfoCommand.class,
                SimCommand.class,
                CheckCommand.class,
                TuneCommand.class,
                DiffCommand.class,
                GoldenCommand.class,
                TraceCommand.class,
                spacetow.cli.mcap.McapCommand.class,
                spacetow.cli.desktop.PlayCommand.class,
                spacetow.cli.desktop.ViewCommand.class,
                spacetow.cli.desktop.RenderCommand.class,
                spacetow.cli.bench.BenchCommand.class,
                CompletionCommand.class,
        })
public final class SpaceTowCommand implements Runnable {

    @Option(names = "--verbose", description = "Print stack traces for errors.", scope = picocli.CommandLine.ScopeType.INHERIT)
    boolean verbose;

    @Option(names = {"-q", "--quiet"}, description = "Show no progress: no bar, no periodic or per-item lines.",
            scope = picocli.CommandLine.ScopeType.INHERIT)
    boolean quiet;

    @picocli.CommandLine.Spec
    picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }
}
