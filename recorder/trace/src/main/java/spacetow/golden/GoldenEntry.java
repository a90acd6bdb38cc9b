package spacetow.golden;

import java.util.Map;
import java.util.TreeMap;
import spacetow.input.Echo;
import spacetow.trace.Runs;

/**
 * One golden trace as the manifest lists it.
 *
 * @param trace the trace's file name inside {@code golden/}, e.g. "level1-complete.mcap"
 * @param level the level number, 1-based
 * @param script the input script it is recorded from, relative to the repository root
 * @param config world configuration overrides ({@code key=value} as for {@code spacetow record
 *     --config}); empty = the level's own configuration
 * @param seed the debris seed
 * @param covers what the trace exercises, for a person choosing which to look at
 * @param branch where the golden continues another one from, or null for a run from the start; a
 *     branch has no configuration of its own (empty) and its seed is unused: both are its parent's
 */
public record GoldenEntry(String trace, int level, String script, Map<String, String> config, long seed,
        String covers, GoldenBranch branch) {
    /** A golden recorded from the start of its level. */
    public GoldenEntry(String trace, int level, String script, Map<String, String> config, long seed, String covers) {
        this(trace, level, script, config, seed, covers, null);
    }

    public GoldenEntry {
        if (!trace.matches("[A-Za-z0-9][A-Za-z0-9_.-]*\\.mcap")) {
            throw new IllegalArgumentException("trace must be a plain file name ending in .mcap but was "
                    + Echo.quote(trace));
        }
        if (level < 1) {
            throw new IllegalArgumentException("level must be >= 1 but was " + level);
        }
        if (script.isEmpty()) {
            throw new IllegalArgumentException("script must name an input script but was empty");
        }
        if (!insideRoot(script)) {
            throw new IllegalArgumentException("script must be a path relative to the repository root, without '..',"
                    + " but was " + Echo.quote(script));
        }
        if (branch != null && !config.isEmpty()) {
            throw new IllegalArgumentException("a branch runs with its parent's configuration, so it has no config of"
                    + " its own but was given " + new TreeMap<>(config));
        }
        if (branch != null && branch.parent().equals(name(trace))) {
            throw new IllegalArgumentException("branch.parent must be another golden but was the entry itself");
        }
        config = new TreeMap<>(config);
    }

    /** A golden that continues {@code branch.parent()} with the inputs of {@code script}, at its parent's level. */
    public static GoldenEntry branch(String trace, int level, String script, GoldenBranch branch, String covers) {
        return new GoldenEntry(trace, level, script, Map.of(), Runs.DEFAULT_SEED, covers, branch);
    }

    public boolean isBranch() {
        return branch != null;
    }

    /**
     * Whether {@code path} stays inside the directory it is resolved against: not absolute (no
     * leading slash or backslash, no drive letter) and no {@code ..} component. Symbolic links are
     * checked where the file is opened ({@link GoldenRepo#script}).
     */
    static boolean insideRoot(String path) {
        if (path.startsWith("/") || path.startsWith("\\") || path.matches("^[A-Za-z]:.*")) {
            return false;
        }
        for (String part : path.split("[/\\\\]")) {
            if (part.equals("..")) {
                return false;
            }
        }
        return true;
    }

    /** The trace's name without ".mcap": what {@code --only} takes. */
    public String name() {
        return name(trace);
    }

    private static String name(String trace) {
        return trace.substring(0, trace.length() - ".mcap".length());
    }

    /** "level1/level1-complete": the test's name. */
    public String label() {
        return "level" + level + "/" + name();
    }
}
