package spacetow.cli;

import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.function.Consumer;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.level.EnumNames;
import spacetow.level.OldSpelling;

/**
 * The deprecation notices for values spelt as they used to be, in files and in {@code --config}:
 * one line each ({@link DeprecatedSpelling}), once per distinct old spelling in a run, naming
 * where it was, the old value and the current spelling.
 */
public final class OldSpellingNotices implements Consumer<OldSpelling> {
    private final CommandSpec spec;
    private final Set<String> told = new TreeSet<>();

    public OldSpellingNotices(CommandSpec spec) {
        this.spec = spec;
    }

    /** A value in a scene or level file. */
    @Override
    public void accept(OldSpelling notice) {
        if (told.add(notice.old())) {
            DeprecatedSpelling.notice(spec, notice.location() + ": " + notice.old(), notice.current());
        }
    }

    /**
     * The enumeration values of a configuration ({@code key=value} entries, as {@code --config}
     * gives them and the golden manifest stores them) checked for old spellings, each noticed as
     * {@code where key=old}; returns the configuration with every value in its current spelling.
     */
    Map<String, String> config(String where, Map<String, String> config) {
        Map<String, String> current = new LinkedHashMap<>(config);
        current(where, current, "integrator", Integrator.class);
        current(where, current, "impulseTiming", ImpulseTiming.class);
        return current;
    }

    private <E extends Enum<E>> void current(String where, Map<String, String> config, String key, Class<E> type) {
        String given = config.get(key);
        E value = given == null ? null : EnumNames.parse(type, given);
        if (value != null && EnumNames.isOldSpelling(value, given)) {
            String kebab = EnumNames.kebab(value);
            if (told.add(given)) {
                DeprecatedSpelling.notice(spec, where + " " + key + "=" + given, key + "=" + kebab);
            }
            config.put(key, kebab);
        }
    }
}
