package spacetow.cli;

import java.io.IOException;
import java.util.List;
import picocli.CommandLine.Command;
import spacetow.golden.GoldenAcceptance;
import spacetow.golden.GoldenPending;

/**
 * {@code spacetow golden accept}: makes pending recordings the goldens, each (trace and manifest)
 * in one atomic step, with the rules for branches that {@code golden review} shares
 * ({@link GoldenAcceptance}): parents first; a branch accepted with its parent is recorded again
 * from the accepted parent before it is accepted; any other branch of an accepted parent is
 * verified again, left pending if it now differs.
 */
@Command(name = "accept", mixinStandardHelpOptions = true,
        description = {"Make pending recordings the stored goldens.",
                "Each replaces golden/NAME.mcap (an added golden also joins the manifest) in one atomic step.",
                "Parents go before their branches: a branch accepted with its parent is first recorded again from",
                "the accepted parent; any other branch of it is verified again and left pending if it differs.",
                "Every name is checked first, so a bad one changes nothing. Refused in CI.",
                "Exit 0 done, 2 bad name or refused."})
final class GoldenAcceptCommand extends PendingDecisionCommand {
    private GoldenAcceptance acceptance;

    @Override
    String command() {
        return "golden accept";
    }

    @Override
    boolean needsReadable() {
        return true;
    }

    @Override
    List<String> order(GoldenPending pending, List<String> names) {
        acceptance = GoldenAcceptance.of(golden.repo(), names);
        return acceptance.order();
    }

    @Override
    String decide(GoldenPending pending, String name) throws IOException {
        acceptance.prepare(name);
        return acceptance.accept(name);
    }

    @Override
    String done(int count) {
        return count + " accepted; commit golden/ with the change that caused them";
    }
}
