package spacetow.fuzz;

import java.util.List;

/** The fuzzed readers, by name. */
public final class FuzzTargets {
    private FuzzTargets() {
    }

    /** mcap, level and input, in that order. */
    public static List<FuzzTarget> all() {
        return List.of(new McapTarget(), new LevelTarget(), new InputScriptTarget());
    }

    /** The target called {@code name}; rejects any other name, listing the known ones. */
    public static FuzzTarget named(String name) {
        for (FuzzTarget target : all()) {
            if (target.name().equals(name)) {
                return target;
            }
        }
        throw new IllegalArgumentException("fuzz target must be one of mcap, level, input but was '" + name + "'");
    }
}
