package spacetow.cli;

import java.io.IOException;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import picocli.CommandLine.Command;
import spacetow.golden.GoldenEntry;
import spacetow.golden.GoldenOrder;
import spacetow.golden.GoldenPending;
import spacetow.golden.GoldenRepo;
import spacetow.golden.GoldenResult;
import spacetow.golden.GoldenVerifier;

/**
 * {@code spacetow golden accept}: makes pending recordings the goldens, each (trace and manifest)
 * in one atomic step. A branch is recorded from its parent's stored trace, so parents are accepted
 * first; a branch accepted with its parent is recorded again from the accepted parent before it is
 * accepted, and a branch of an accepted parent that is not being accepted is verified again, left
 * pending if it now differs.
 */
@Command(name = "accept", mixinStandardHelpOptions = true,
        description = {"Make pending recordings the stored goldens.",
                "Each replaces golden/NAME.mcap (an added golden also joins the manifest) in one atomic step.",
                "Parents go before their branches: a branch accepted with its parent is first recorded again from",
                "the accepted parent; any other branch of it is verified again and left pending if it differs.",
                "Every name is checked first, so a bad one changes nothing. Refused in CI.",
                "Exit 0 done, 2 bad name or refused."})
final class GoldenAcceptCommand extends PendingDecisionCommand {
    /** Names accepted so far in this run. */
    private final Set<String> accepted = new TreeSet<>();
    private List<String> chosen = List.of();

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
        chosen = pending.acceptOrder(names);
        return chosen;
    }

    @Override
    String decide(GoldenPending pending, String name) throws IOException {
        boolean added = pending.isNew(name);
        GoldenEntry entry = pending.entry(name);
        String rerecorded = "";
        if (entry.isBranch() && accepted.contains(entry.branch().parent())) {
            pending.rerecord(name);
            rerecorded = " (recorded again from the accepted " + entry.branch().parent() + " first)";
        }
        pending.accept(name);
        accepted.add(name);
        StringBuilder line = new StringBuilder("accepted " + name + ": golden/" + name + ".mcap "
                + (added ? "added to the manifest" : "replaced") + rerecorded);
        GoldenRepo repo = golden.repo();
        GoldenVerifier verifier = new GoldenVerifier(repo, true);
        for (GoldenEntry branch : GoldenOrder.branchesOf(repo.manifest(), name)) {
            if (!chosen.contains(branch.name())) {
                GoldenResult result = verifier.verify(branch);
                line.append('\n').append(branch.name()).append(", a branch of it, verified again: ")
                        .append(result.ok() ? "ok" : result.summary() + (result.fresh() == null ? ""
                                : "; pending for review as " + repo.relative(result.fresh())));
            }
        }
        return line.toString();
    }

    @Override
    String done(int count) {
        return count + " accepted; commit golden/ with the change that caused them";
    }
}
