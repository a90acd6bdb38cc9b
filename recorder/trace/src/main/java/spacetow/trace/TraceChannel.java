package spacetow.trace;

/**
 * The channels of a trace, with their fixed ids (schema id = channel id), topics and the names of
 * their JSON Schemas (resources under {@code spacetow/trace/schemas/}).
 */
enum TraceChannel {
    INPUT(1, TraceFormat.INPUT, "spacetow.Input"),
    STATE(2, TraceFormat.STATE, "spacetow.State"),
    EVENTS(3, TraceFormat.EVENTS, "spacetow.Event"),
    SCENE(4, TraceFormat.SCENE, "spacetow.Scene"),
    KEYFRAMES(5, TraceFormat.KEYFRAMES, "spacetow.Keyframe"),
    FOXGLOVE_SCENE(6, TraceFormat.FOXGLOVE_SCENE, "foxglove.SceneUpdate"),
    FOXGLOVE_LOG(7, TraceFormat.FOXGLOVE_LOG, "foxglove.Log");

    final int id;
    final String topic;
    final String schemaName;

    TraceChannel(int id, String topic, String schemaName) {
        this.id = id;
        this.topic = topic;
        this.schemaName = schemaName;
    }

    boolean isFoxglove() {
        return this == FOXGLOVE_SCENE || this == FOXGLOVE_LOG;
    }

    /** The schema resource: our own under schemas/, Foxglove's published ones under foxglove/. */
    String schemaResource() {
        return isFoxglove()
                ? "/spacetow/trace/foxglove/" + schemaName.substring("foxglove.".length()) + ".json"
                : "/spacetow/trace/schemas/" + schemaName + ".json";
    }
}
