package spacetow.cli;

import java.nio.file.FileSystems;
import java.nio.file.Path;
import java.nio.file.PathMatcher;
import java.util.ArrayList;
import java.util.List;
import java.util.TreeSet;
import spacetow.golden.GoldenException;
import spacetow.golden.GoldenPending;

/**
 * Which pending goldens {@code golden accept}, {@code reject} and {@code review} act on: the names
 * given (in any form {@link GoldenSelection} takes, globs included) or {@code --all}, checked
 * together before anything is changed, so a bad name changes nothing.
 */
final class PendingSelection {
    private PendingSelection() {
    }

    /**
     * {@code readable}: also check that each pending trace reads and has a manifest entry (accept,
     * review); reject only needs the file to be there, so a damaged recording can be dropped.
     */
    static List<String> resolve(GoldenPending pending, List<String> names, boolean all, String command,
            boolean emptyMeansAll, boolean readable) {
        List<String> available = names(pending);
        List<String> result = all || emptyMeansAll && (names == null || names.isEmpty()) ? available
                : named(available, names, command);
        if (readable) {
            try {
                pending.check(result);
            } catch (GoldenException e) {
                throw new UserInputException(e.getMessage(), e);
            }
        }
        return result;
    }

    private static List<String> named(List<String> available, List<String> names, String command) {
        if (names == null || names.isEmpty()) {
            throw new UserInputException(command + ": name the pending goldens or give --all; pending: " + list(available));
        }
        TreeSet<String> chosen = new TreeSet<>();
        for (String name : names) {
            String bare = GoldenSelection.bare(name);
            List<String> these = new ArrayList<>();
            PathMatcher glob = bare.matches(".*[*?\\[{].*") ? FileSystems.getDefault().getPathMatcher("glob:" + bare) : null;
            for (String p : available) {
                if (glob != null ? glob.matches(Path.of(p)) : p.equals(bare)) {
                    these.add(p);
                }
            }
            if (these.isEmpty()) {
                throw new UserInputException(command + " " + name + ": no pending change of that name; pending: "
                        + list(available));
            }
            chosen.addAll(these);
        }
        return new ArrayList<>(chosen);
    }

    private static List<String> names(GoldenPending pending) {
        try {
            return pending.names();
        } catch (GoldenException e) {
            throw new UserInputException(e.getMessage(), e);
        }
    }

    static String list(List<String> names) {
        return names.isEmpty() ? "none" : String.join(", ", names);
    }
}
