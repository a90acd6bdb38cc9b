package spacetow.cli;

import java.util.ArrayList;
import java.util.List;
import spacetow.golden.GoldenEntry;
import spacetow.golden.GoldenManifest;

/**
 * Which manifest entries a golden command works on: {@code --only} names, {@code --level}, then
 * {@code --shard K/N} (entry i, 0-based in manifest order, belongs to shard i mod N + 1), so N CI
 * machines each running one shard cover every entry exactly once.
 */
final class GoldenSelection {
    private GoldenSelection() {
    }

    static List<GoldenEntry> select(GoldenManifest manifest, List<String> only, Integer level, String shard) {
        List<GoldenEntry> chosen = new ArrayList<>();
        if (only != null && !only.isEmpty()) {
            for (String name : only) {
                GoldenEntry entry = manifest.entry(name.endsWith(".mcap") ? name.substring(0, name.length() - 5) : name);
                if (entry == null) {
                    throw new UserInputException("--only " + name + ": no manifest entry has that name; entries: "
                            + names(manifest.entries()));
                }
                chosen.add(entry);
            }
        } else {
            chosen.addAll(manifest.entries());
        }
        if (level != null) {
            chosen.removeIf(e -> e.level() != level);
            if (chosen.isEmpty()) {
                throw new UserInputException("--level " + level + ": no selected manifest entry is of that level");
            }
        }
        if (shard == null) {
            return chosen;
        }
        int[] kn = shard(shard);
        List<GoldenEntry> mine = new ArrayList<>();
        for (int i = 0; i < chosen.size(); i++) {
            if (i % kn[1] == kn[0] - 1) {
                mine.add(chosen.get(i));
            }
        }
        return mine;
    }

    /** "2/3" as {2, 3}; 1 <= K <= N. */
    static int[] shard(String text) {
        int slash = text.indexOf('/');
        try {
            if (slash > 0) {
                int k = Integer.parseInt(text.substring(0, slash));
                int n = Integer.parseInt(text.substring(slash + 1));
                if (n >= 1 && k >= 1 && k <= n) {
                    return new int[] {k, n};
                }
            }
        } catch (NumberFormatException e) {
            // reported below with the expected form
        }
        throw new UserInputException("--shard must be K/N with 1 <= K <= N, e.g. 2/3, but was '" + text + "'");
    }

    private static String names(List<GoldenEntry> entries) {
        StringBuilder sb = new StringBuilder();
        for (GoldenEntry e : entries) {
            sb.append(sb.length() == 0 ? "" : ", ").append(e.name());
        }
        return sb.toString();
    }
}
