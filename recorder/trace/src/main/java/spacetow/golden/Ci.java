package spacetow.golden;

import java.util.Locale;
import java.util.Map;

/**
 * Whether a run is in CI, where nothing is ever written to {@code golden/}: the {@code CI}
 * environment variable set to anything except empty, {@code 0} or {@code false} (the convention
 * CI services and Jest's {@code --ci} share), unless the command line says otherwise.
 */
public final class Ci {
    private Ci() {
    }

    /** CI as the environment says. */
    public static boolean on(Map<String, String> environment) {
        String value = environment.get("CI");
        if (value == null) {
            return false;
        }
        String v = value.trim().toLowerCase(Locale.ROOT);
        return !v.isEmpty() && !v.equals("0") && !v.equals("false");
    }

    /** {@code --ci} (true) or {@code --no-ci} (false) when given, else the environment. */
    public static boolean on(Boolean override, Map<String, String> environment) {
        return override != null ? override : on(environment);
    }

    /** "CI=true in the environment" or "--ci": why CI is on, for refusals. */
    public static String why(Boolean override, Map<String, String> environment) {
        return override != null ? "--ci was given" : "the CI environment variable is set (CI=" + environment.get("CI") + ")";
    }
}
