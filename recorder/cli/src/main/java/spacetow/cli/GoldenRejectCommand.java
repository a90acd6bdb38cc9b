package spacetow.cli;

import java.io.IOException;
import picocli.CommandLine.Command;
import spacetow.golden.GoldenPending;

/** {@code spacetow golden reject}: drops pending recordings, leaving the goldens as they are. */
@Command(name = "reject", mixinStandardHelpOptions = true,
        description = {"Delete pending recordings; the stored goldens stay as they are.",
                "Every name is checked first, so a bad one changes nothing. Refused in CI.",
                "Exit 0 done, 2 bad name or refused."})
final class GoldenRejectCommand extends PendingDecisionCommand {
    @Override
    String command() {
        return "golden reject";
    }

    @Override
    boolean needsReadable() {
        return false;
    }

    @Override
    String decide(GoldenPending pending, String name) throws IOException {
        pending.reject(name);
        return "rejected " + name + ": golden/.pending/" + name + ".mcap deleted";
    }

    @Override
    String done(int count) {
        return count + " rejected";
    }
}
