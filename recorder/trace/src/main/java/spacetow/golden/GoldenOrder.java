package spacetow.golden;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.Comparator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;

/**
 * Goldens that are branches of others ({@link GoldenBranch}): the checks a manifest passes, and
 * the order goldens are recorded in. A branch is recorded from its parent's stored trace, so a
 * parent is recorded before its branches; otherwise the order is the manifest's (deterministic:
 * a stable sort by how many parents lie above an entry).
 */
public final class GoldenOrder {
    private GoldenOrder() {
    }

    /**
     * Checks that every branch names a golden of the manifest, runs on that golden's level, and
     * leads back through its parents to a golden recorded from the start (no cycle); a
     * {@link GoldenException} naming {@code file} and the entry otherwise.
     */
    static void check(Path file, List<GoldenEntry> entries) {
        for (int i = 0; i < entries.size(); i++) {
            GoldenEntry entry = entries.get(i);
            if (!entry.isBranch()) {
                continue;
            }
            String where = file + ": entries[" + i + "] (" + entry.name() + ")";
            GoldenEntry parent = find(entries, entry.branch().parent());
            if (parent == null) {
                throw new GoldenException(where + ": branch.parent " + entry.branch().parent()
                        + " is not a golden of the manifest, expected one of: " + names(entries));
            }
            if (parent.level() != entry.level()) {
                throw new GoldenException(where + ": level " + entry.level() + " but its parent " + parent.name()
                        + " is of level " + parent.level() + ", expected the same (a branch runs on its parent's level)");
            }
            List<String> chain = new ArrayList<>(List.of(entry.name()));
            for (GoldenEntry e = parent; e != null; e = e.isBranch() ? find(entries, e.branch().parent()) : null) {
                boolean seen = chain.contains(e.name());
                chain.add(e.name());
                if (seen) {
                    throw new GoldenException(where + ": branch.parent makes a cycle " + String.join(" -> ", chain)
                            + ", expected the parents to lead back to a golden recorded from the start");
                }
            }
        }
    }

    /** {@code chosen} in recording order: parents before their branches, otherwise as given. */
    public static List<GoldenEntry> parentsFirst(GoldenManifest manifest, Collection<GoldenEntry> chosen) {
        List<GoldenEntry> ordered = new ArrayList<>(chosen);
        ordered.sort(Comparator.comparingInt(e -> depth(manifest, e)));
        return ordered;
    }

    /**
     * {@code chosen} with every branch of a chosen golden added (and theirs), in recording order:
     * a branch must be recorded again after its parent is.
     */
    public static List<GoldenEntry> withBranches(GoldenManifest manifest, Collection<GoldenEntry> chosen) {
        Set<String> names = new LinkedHashSet<>();
        chosen.forEach(e -> names.add(e.name()));
        boolean grew = true;
        while (grew) {
            grew = false;
            for (GoldenEntry e : manifest.entries()) {
                if (e.isBranch() && names.contains(e.branch().parent())) {
                    grew |= names.add(e.name());
                }
            }
        }
        List<GoldenEntry> all = new ArrayList<>();
        for (GoldenEntry e : manifest.entries()) {
            if (names.contains(e.name())) {
                all.add(e);
            }
        }
        return parentsFirst(manifest, all);
    }

    /** The goldens of the manifest that are branches of {@code name}, in manifest order. */
    public static List<GoldenEntry> branchesOf(GoldenManifest manifest, String name) {
        List<GoldenEntry> branches = new ArrayList<>();
        for (GoldenEntry e : manifest.entries()) {
            if (e.isBranch() && e.branch().parent().equals(name)) {
                branches.add(e);
            }
        }
        return branches;
    }

    /** How many parents lie above {@code entry} (0 for a golden from the start); the manifest has no cycle. */
    private static int depth(GoldenManifest manifest, GoldenEntry entry) {
        int depth = 0;
        for (GoldenEntry e = entry; e != null && e.isBranch(); e = manifest.entry(e.branch().parent())) {
            depth++;
        }
        return depth;
    }

    private static GoldenEntry find(List<GoldenEntry> entries, String name) {
        for (GoldenEntry e : entries) {
            if (e.name().equals(name)) {
                return e;
            }
        }
        return null;
    }

    private static String names(List<GoldenEntry> entries) {
        List<String> names = new ArrayList<>();
        entries.forEach(e -> names.add(e.name()));
        return String.join(", ", names);
    }
}
