package spacetow.cli;

import java.util.Set;
import java.util.TreeSet;
import java.util.function.Consumer;
import picocli.CommandLine.Model.CommandSpec;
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

    /** A value given to an option as {@code key=old}, such as {@code --config integrator=SEMI_IMPLICIT_EULER}. */
    void option(String option, String key, String old, String current) {
        if (told.add(old)) {
            DeprecatedSpelling.notice(spec, option + " " + key + "=" + old, key + "=" + current);
        }
    }
}
