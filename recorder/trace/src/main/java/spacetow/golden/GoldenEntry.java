package spacetow.golden;

import java.util.Map;
import java.util.TreeMap;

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
 */
public record GoldenEntry(String trace, int level, String script, Map<String, String> config, long seed,
        String covers) {
    public GoldenEntry {
        if (!trace.matches("[A-Za-z0-9][A-Za-z0-9_.-]*\\.mcap")) {
            throw new IllegalArgumentException("trace must be a plain file name ending in .mcap but was '" + trace + "'");
        }
        if (level < 1) {
            throw new IllegalArgumentException("level must be >= 1 but was " + level);
        }
        if (script.isEmpty()) {
            throw new IllegalArgumentException("script must name an input script but was empty");
        }
        config = new TreeMap<>(config);
    }

    /** The trace's name without ".mcap": what {@code --only} takes. */
    public String name() {
        return trace.substring(0, trace.length() - ".mcap".length());
    }

    /** "level1/level1-complete": the test's name. */
    public String label() {
        return "level" + level + "/" + name();
    }
}
