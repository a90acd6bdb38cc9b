package spacetow.cli;

import java.util.Locale;

/** Simulated durations for people: "12.34 s". */
final class Durations {
    private Durations() {
    }

    static String seconds(long updates, double deltaT) {
        return String.format(Locale.ROOT, "%.2f s", updates * deltaT);
    }
}
