package spacetow.bench;

/** A scene of the accuracy study: something to simulate at a {@link Setting} and judge against a known answer. */
interface Scenario {
    /** The name used in the CSV and the plots, e.g. {@code free_fall}. */
    String name();

    /**
     * What the primary error measures, e.g. {@code position_m} or {@code relative_period}; a
     * position error in metres unless the scene says otherwise.
     */
    default String errorKind() {
        return "position_m";
    }

    /** A fresh run of the scene at {@code setting}. */
    Trial start(Setting setting);
}
