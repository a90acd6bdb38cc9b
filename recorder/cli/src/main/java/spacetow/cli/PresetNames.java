package spacetow.cli;

import crappy.world.Preset;
import java.util.Locale;
import picocli.CommandLine.Model.CommandSpec;

/**
 * The names users give the solver presets. The middle one is {@code balanced}: it is not the
 * engine's default configuration (semi-implicit Euler, 100 × 2), so the old name {@code default}
 * misled; it keeps working with a notice.
 */
public final class PresetNames {
    /** As shown in help. */
    public static final String LABELS = "fast|balanced|accurate";

    private PresetNames() {
    }

    /** The name users type for {@code preset}. */
    public static String label(Preset preset) {
        return preset == Preset.DEFAULT ? "balanced" : preset.label();
    }

    /** The preset called {@code name} (case-insensitive), for {@code option}; a bad name is bad input. */
    public static Preset named(CommandSpec spec, String option, String name) {
        String n = name.trim().toLowerCase(Locale.ROOT);
        switch (n) {
            case "fast":
                return Preset.FAST;
            case "balanced":
                return Preset.DEFAULT;
            case "accurate":
                return Preset.ACCURATE;
            case "default":
                DeprecatedSpelling.notice(spec, option + " default", option + " balanced (the same settings; they"
                        + " are not the engine's default configuration)");
                return Preset.DEFAULT;
            default:
                throw new UserInputException(option + ": preset must be one of fast, balanced, accurate but was '"
                        + name + "'");
        }
    }
}
