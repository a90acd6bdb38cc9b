package spacetow.trace;

/**
 * The channels of a trace, with their fixed ids (schema id = channel id), topics and schema
 * names. Version 1 embeds JSON Schemas (resources under {@code spacetow/trace/schemas/} and
 * {@code spacetow/trace/foxglove/}); version 2 embeds each message's Protobuf
 * {@code FileDescriptorSet} ({@link TraceDescriptors}), compiled from {@code src/main/proto}.
 */
enum TraceChannel {
    INPUT(1, TraceFormat.INPUT, "spacetow.Input"),
    STATE(2, TraceFormat.STATE, "spacetow.State"),
    EVENTS(3, TraceFormat.EVENTS, "spacetow.Event"),
    SCENE(4, TraceFormat.SCENE, "spacetow.Scene"),
    KEYFRAMES(5, TraceFormat.KEYFRAMES, "spacetow.Keyframe"),
    FOXGLOVE_SCENE(6, TraceFormat.FOXGLOVE_SCENE, "foxglove.SceneUpdate"),
    FOXGLOVE_LOG(7, TraceFormat.FOXGLOVE_LOG, "foxglove.Log"),
    FOXGLOVE_LEVEL(8, TraceFormat.FOXGLOVE_LEVEL, "foxglove.SceneUpdate"),
    FOXGLOVE_TRANSFORMS(9, TraceFormat.FOXGLOVE_TRANSFORMS, "foxglove.FrameTransforms"),
    CONTACTS(10, TraceFormat.CONTACTS, "spacetow.Contacts"),
    FOXGLOVE_CONTACTS(11, TraceFormat.FOXGLOVE_CONTACTS, "foxglove.SceneUpdate");

    final int id;
    final String topic;
    final String schemaName;

    TraceChannel(int id, String topic, String schemaName) {
        this.id = id;
        this.topic = topic;
        this.schemaName = schemaName;
    }

    /** The channel of {@code topic}; only called with a trace topic. */
    static TraceChannel ofTopic(String topic) {
        for (TraceChannel channel : values()) {
            if (channel.topic.equals(topic)) {
                return channel;
            }
        }
        throw new IllegalArgumentException("no trace channel has topic " + topic);
    }

    boolean isFoxglove() {
        return schemaName.startsWith("foxglove.");
    }

    /** The contact channels, written only when a recording asks for contacts. */
    boolean isContacts() {
        return this == CONTACTS || this == FOXGLOVE_CONTACTS;
    }

    /** Whether a recording with {@code options} writes this channel. */
    boolean writtenWith(RecordingOptions options) {
        return (!isFoxglove() || options.foxglove()) && (!isContacts() || options.contacts())
                && inVersion(options.formatVersion());
    }

    /** Whether a trace of format {@code version} has this channel (those after /foxglove/log are new in version 2). */
    boolean inVersion(int version) {
        return version >= TraceFormat.VERSION || id <= FOXGLOVE_LOG.id;
    }

    /** Version 1's JSON Schema resource: our own under schemas/, Foxglove's published ones under foxglove/. */
    String schemaResource() {
        return isFoxglove()
                ? "/spacetow/trace/foxglove/" + schemaName.substring("foxglove.".length()) + ".json"
                : "/spacetow/trace/schemas/" + schemaName + ".json";
    }
}
