package spacetow.trace;

import java.util.List;

/**
 * Which rows {@code spacetow bench record} measures: by name (a row's first column without its
 * spaces: {@code level1}, {@code level1+c}, {@code 1000+f}, {@code longplay}) and by preset, so a
 * paired rerun of one row costs that row alone. Every name and preset is checked against the
 * bench's own list, and an unknown one is refused with that list.
 */
public record RecordBenchRows(List<String> names, List<String> presets) {
    /** Every row, in the order the bench measures them. */
    public static final List<String> NAMES = List.of("level1", "level1+c", "level1+fc", "level2", "level3",
            "1000body", "1000+f", "longplay");
    /** The presets the rows are measured at; long play is measured at the engine defaults only. */
    public static final List<String> PRESETS = List.of("default", "fast");

    public RecordBenchRows {
        names = List.copyOf(names);
        presets = List.copyOf(presets);
        checkNames(names);
        checkPresets(presets);
    }

    /** Every row at every preset. */
    public static RecordBenchRows all() {
        return new RecordBenchRows(NAMES, PRESETS);
    }

    /** Whether the row labelled {@code label} (as its first column prints it) is measured at {@code preset}. */
    boolean includes(String label, String preset) {
        return names.contains(label.replace(" ", "")) && presets.contains(preset);
    }

    /** Refuses a name that is not in {@link #NAMES}, naming them. */
    public static void checkNames(List<String> names) {
        check("row", names, NAMES);
    }

    /** Refuses a preset that is not in {@link #PRESETS}, naming them. */
    public static void checkPresets(List<String> presets) {
        check("preset", presets, PRESETS);
    }

    private static void check(String what, List<String> given, List<String> known) {
        for (String name : given) {
            if (!known.contains(name)) {
                throw new IllegalArgumentException(what + " must be one of " + String.join(", ", known) + " but was '"
                        + name + "'");
            }
        }
    }
}
