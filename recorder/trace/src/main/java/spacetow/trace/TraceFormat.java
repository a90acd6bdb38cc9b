package spacetow.trace;

/**
 * The names and numbers that make up the trace format (docs/trace-format.md): its version,
 * channel topics, schema names, metadata record names and defaults. Changing any of them is a
 * format change and follows the versioning policy in that document.
 */
public final class TraceFormat {
    /** Raised on any change a version-1 reader could not read or would misread. */
    public static final int VERSION = 1;
    /** The MCAP Header profile of every trace. */
    public static final String PROFILE = "spacetow";
    /** The MCAP Header library: deliberately without a version, so the bytes do not change with releases. */
    public static final String LIBRARY = "spacetow-recorder";

    public static final String INPUT = "/input";
    public static final String STATE = "/state";
    public static final String EVENTS = "/events";
    public static final String SCENE = "/scene";
    public static final String KEYFRAMES = "/keyframes";
    public static final String FOXGLOVE_SCENE = "/foxglove/scene";
    public static final String FOXGLOVE_LOG = "/foxglove/log";

    /** Metadata record with what a replay needs; compared between traces. */
    public static final String RUN_METADATA = "spacetow.run";
    /** Metadata record with the recording machine's JDK and OS; never compared. */
    public static final String ENVIRONMENT_METADATA = "spacetow.environment";

    /** A keyframe every this many updates unless told otherwise. */
    public static final int DEFAULT_KEYFRAME_EVERY = 500;

    private TraceFormat() {
    }

    /** MCAP log time of the end of update {@code update}: simulated nanoseconds, never wall time. */
    public static long logTime(long update, double deltaT) {
        return Math.round(update * deltaT * 1e9);
    }
}
