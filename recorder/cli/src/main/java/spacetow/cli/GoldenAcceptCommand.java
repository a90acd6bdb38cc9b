package spacetow.cli;

import java.io.IOException;
import picocli.CommandLine.Command;
import spacetow.golden.GoldenPending;

/** {@code spacetow golden accept}: makes pending recordings the goldens, each (trace and manifest) in one atomic step. */
@Command(name = "accept", mixinStandardHelpOptions = true,
        description = {"Make pending recordings the stored goldens.",
                "Each replaces golden/NAME.mcap (an added golden also joins the manifest) in one atomic step.",
                "Every name is checked first, so a bad one changes nothing. Refused in CI.",
                "Exit 0 done, 2 bad name or refused."})
final class GoldenAcceptCommand extends PendingDecisionCommand {
    @Override
    String command() {
        return "golden accept";
    }

    @Override
    boolean needsReadable() {
        return true;
    }

    @Override
    String decide(GoldenPending pending, String name) throws IOException {
        boolean added = pending.isNew(name);
        pending.accept(name);
        return "accepted " + name + ": golden/" + name + ".mcap " + (added ? "added to the manifest" : "replaced");
    }

    @Override
    String done(int count) {
        return count + " accepted; commit golden/ with the change that caused them";
    }
}
