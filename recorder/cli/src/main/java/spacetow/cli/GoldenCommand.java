package spacetow.cli;

import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/** {@code spacetow golden}: the golden-trace regression suite (docs/golden.md). */
@Command(name = "golden", mixinStandardHelpOptions = true,
        description = {"The golden-trace regression suite (docs/golden.md).",
                "Verify the goldens against what the code records today; review, accept or reject the pending",
                "recordings a verify leaves; add new goldens; or re-record them at once."},
        subcommands = {GoldenVerifyCommand.class, GoldenPendingCommand.class, GoldenReviewCommand.class,
                GoldenAcceptCommand.class, GoldenRejectCommand.class, GoldenAddCommand.class, GoldenUpdateCommand.class})
final class GoldenCommand implements Runnable {
    @Spec
    CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }
}
