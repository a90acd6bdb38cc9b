package spacetow.trace;

/**
 * The names and numbers that make up the trace format (docs/trace-format.md): its version,
 * channel topics, schema names, metadata record names and defaults. Changing any of them is a
 * format change and follows the versioning policy in that document.
 */
public final class TraceFormat {
    /** The version written: raised on any change an older reader could not read or would misread. */
    public static final int VERSION = 2;
    /** JSON messages with JSON Schemas; still read, and written on request. */
    public static final int VERSION_1 = 1;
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
    /** Version 2: the level's static bodies, once, apart from the moving ones so a seek keeps it on screen. */
    public static final String FOXGLOVE_LEVEL = "/foxglove/level";
    /** Version 2: one transform per moving body (frame {@code world} to the body's role). */
    public static final String FOXGLOVE_TRANSFORMS = "/foxglove/transforms";

    /** Version 2, with {@code --contacts}: every contact point of every update. */
    public static final String CONTACTS = "/contacts";
    /** Version 2, with {@code --contacts} and Foxglove on: the contact normals as arrows. */
    public static final String FOXGLOVE_CONTACTS = "/foxglove/contacts";

    /** Metadata record with what a replay needs; compared between traces. */
    public static final String RUN_METADATA = "spacetow.run";
    /** Metadata record with the recording machine's JDK and OS; never compared. */
    public static final String ENVIRONMENT_METADATA = "spacetow.environment";

    /**
     * Run metadata of a branched trace ({@code record --from-trace}): the parent trace's file name,
     * the SHA-256 of its bytes, and the update of the parent the branch continues from.
     */
    public static final String PARENT_FILE = "parent_file";
    public static final String PARENT_SHA256 = "parent_sha256";
    public static final String PARENT_UPDATE = "parent_update";
    public static final String PARENT_STATE_HASH = "parent_state_hash";
    /**
     * Run metadata: the state-hash definition ({@code crappy.world.StateHash#DEFINITION}) the
     * trace's hashes were made with. Traces recorded before the key was written do not have it.
     */
    public static final String HASH_VERSION = "hash_version";

    /** A keyframe every this many updates unless told otherwise. */
    public static final int DEFAULT_KEYFRAME_EVERY = 500;

    /** Formats this reader knows. */
    public static boolean isKnown(int version) {
        return version == VERSION_1 || version == VERSION;
    }

    private TraceFormat() {
    }

    /** MCAP log time of the end of update {@code update}: simulated nanoseconds, never wall time. */
    public static long logTime(long update, double deltaT) {
        return Math.round(update * deltaT * 1e9);
    }
}
