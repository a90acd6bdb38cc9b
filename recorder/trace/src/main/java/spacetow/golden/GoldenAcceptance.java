package spacetow.golden;

import java.io.IOException;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;

/**
 * Accepting pending goldens in one command ({@code golden accept} and {@code golden review} both
 * go through it), where a branch is recorded from its parent's stored trace and so depends on
 * what was accepted before it:
 * <ul>
 * <li>the goldens are decided parents first ({@link #order});
 * <li>a branch whose parent was accepted earlier in the command is recorded again from the
 *     accepted parent before it is shown or accepted ({@link #prepare});
 * <li>after a parent is accepted, each branch of it that the command will not come to is verified
 *     again, and left pending if it now differs ({@link #accept});
 * <li>branches the command was to come to but did not (a review that quit) are verified again at
 *     the end ({@link #finish}).
 * </ul>
 * Hold the lock on golden/ throughout.
 */
public final class GoldenAcceptance {
    private final GoldenRepo repo;
    private final GoldenPending pending;
    /** Names still to be decided, in order. */
    private final Set<String> coming;
    /** Names accepted so far. */
    private final Set<String> accepted = new TreeSet<>();
    /** Branches of accepted goldens that were still to come when their parent was accepted. */
    private final Set<String> owed = new LinkedHashSet<>();
    /** Branches recorded again from their accepted parent by {@link #prepare}. */
    private final Set<String> recordedAgain = new TreeSet<>();

    private GoldenAcceptance(GoldenRepo repo, List<String> order) {
        this.repo = repo;
        this.pending = repo.pending();
        this.coming = new LinkedHashSet<>(order);
    }

    /** An acceptance of {@code names} (pending goldens, checked readable), decided in {@link #order}. */
    public static GoldenAcceptance of(GoldenRepo repo, List<String> names) {
        return new GoldenAcceptance(repo, repo.pending().acceptOrder(names));
    }

    /** The order the goldens are decided in: a parent before its branches, otherwise as given. */
    public List<String> order() {
        return new ArrayList<>(coming);
    }

    /**
     * Before deciding {@code name}: a branch of a golden accepted earlier in this command is
     * recorded again from the accepted parent. Returns the line saying so, or "" when nothing was done.
     */
    public String prepare(String name) throws IOException {
        GoldenEntry entry = pending.entry(name);
        if (!entry.isBranch() || !accepted.contains(entry.branch().parent())) {
            return "";
        }
        pending.rerecord(name);
        owed.remove(name);
        recordedAgain.add(name);
        return name + ": recorded again from the accepted " + entry.branch().parent();
    }

    /**
     * Accepts {@code name} ({@link #prepare} it first; its pending trace must read) and verifies again each branch of it that
     * this command will not come to. Returns the lines to print: the accept, then one per branch.
     */
    public String accept(String name) throws IOException {
        boolean added = pending.isNew(name);
        GoldenEntry entry = pending.entry(name);
        pending.accept(name);
        passed(name);
        accepted.add(name);
        StringBuilder line = new StringBuilder("accepted " + name + ": golden/" + name + ".mcap "
                + (added ? "added to the manifest" : "replaced"));
        if (recordedAgain.contains(name)) {
            line.append(" (recorded again from the accepted ").append(entry.branch().parent()).append(" first)");
        }
        for (GoldenEntry branch : GoldenOrder.branchesOf(repo.manifest(), name)) {
            if (coming.contains(branch.name())) {
                owed.add(branch.name());
            } else {
                line.append('\n').append(verifyAgain(branch, "it"));
            }
        }
        return line.toString();
    }

    /** {@code name} was decided otherwise (rejected, skipped): the command no longer comes to it. */
    public void passed(String name) {
        coming.remove(name);
    }

    /**
     * The end of the command: each branch of an accepted golden that the command was to come to
     * and did not reach is verified again. Returns one line per such branch.
     */
    public List<String> finish() {
        List<String> lines = new ArrayList<>();
        for (String name : owed) {
            GoldenEntry branch = repo.manifest().entry(name);
            if (coming.contains(name)) {
                lines.add(verifyAgain(branch, branch.branch().parent()));
            }
        }
        owed.clear();
        return lines;
    }

    /** Verifies {@code branch} again (of {@code parent}: its name, or "it" after the parent's line). */
    private String verifyAgain(GoldenEntry branch, String parent) {
        GoldenResult result = new GoldenVerifier(repo, true).verify(branch);
        return branch.name() + ", a branch of " + parent + ", verified again: " + (result.ok() ? "ok"
                : result.summary() + (result.fresh() == null ? "" : "; pending for review as "
                        + repo.relative(result.fresh())));
    }
}
