package spacetow.cli;

import java.nio.file.FileSystems;
import java.nio.file.Path;
import java.nio.file.PathMatcher;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import spacetow.golden.GoldenEntry;
import spacetow.golden.GoldenManifest;

/**
 * Which manifest entries a golden command works on: {@code --only} names, {@code --level}, then
 * {@code --shard K/N} (entry i, 0-based in manifest order, belongs to shard i mod N + 1), so N CI
 * machines each running one shard cover every entry exactly once. A name may be written as the
 * golden's name ({@code level1-crash}), its file ({@code golden/level1-crash.mcap}), its test name
 * ({@code level1/level1-crash}) or a glob over names ({@code level1-*}); entries come in manifest
 * order whatever the order of the names.
 */
final class GoldenSelection {
    private GoldenSelection() {
    }

    static List<GoldenEntry> select(GoldenManifest manifest, List<String> only, Integer level, String shard) {
        List<GoldenEntry> chosen = new ArrayList<>();
        if (only != null && !only.isEmpty()) {
            Set<GoldenEntry> matched = new LinkedHashSet<>();
            for (String name : only) {
                List<GoldenEntry> these = matching(manifest.entries(), name);
                if (these.isEmpty()) {
                    throw new UserInputException("--only " + name + ": no golden has that name; goldens: "
                            + names(manifest.entries()));
                }
                matched.addAll(these);
            }
            for (GoldenEntry e : manifest.entries()) {
                if (matched.contains(e)) {
                    chosen.add(e);
                }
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

    /** The entries {@code name} (in any of its written forms, or a glob) names, in manifest order. */
    static List<GoldenEntry> matching(List<GoldenEntry> entries, String name) {
        String bare = bare(name);
        List<GoldenEntry> result = new ArrayList<>();
        if (bare.isEmpty()) {
            return result;
        }
        PathMatcher glob = isGlob(bare) ? FileSystems.getDefault().getPathMatcher("glob:" + bare) : null;
        for (GoldenEntry e : entries) {
            if (glob != null ? glob.matches(Path.of(e.name())) : e.name().equals(bare)) {
                result.add(e);
            }
        }
        return result;
    }

    /** "golden/level1-crash.mcap", "./golden/level1-crash", "level1/level1-crash" -> "level1-crash". */
    static String bare(String name) {
        String n = name.trim();
        if (n.startsWith("./")) {
            n = n.substring(2);
        }
        if (n.startsWith("golden/")) {
            n = n.substring("golden/".length());
        } else if (n.matches("level[0-9]+/.+")) {
            n = n.substring(n.indexOf('/') + 1);
        }
        return n.endsWith(".mcap") ? n.substring(0, n.length() - ".mcap".length()) : n;
    }

    private static boolean isGlob(String name) {
        return name.chars().anyMatch(c -> c == '*' || c == '?' || c == '[' || c == '{');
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

    static String names(List<GoldenEntry> entries) {
        StringBuilder sb = new StringBuilder();
        for (GoldenEntry e : entries) {
            sb.append(sb.length() == 0 ? "" : ", ").append(e.name());
        }
        return sb.toString();
    }
}
