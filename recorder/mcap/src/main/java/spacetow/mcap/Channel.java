package spacetow.mcap;

import java.util.Map;

/** A channel: id, schema id (0 for schemaless), topic, message encoding and user metadata. */
public record Channel(int id, int schemaId, String topic, String messageEncoding, Map<String, String> metadata)
        implements McapRecord {
    public Channel {
        Fields.u16("channel id", id);
        Fields.u16("schema id", schemaId);
        Fields.text("topic", topic);
        Fields.text("messageEncoding", messageEncoding);
        metadata = Fields.map("metadata", metadata);
    }

    @Override
    public int opcode() {
        return Opcode.CHANNEL;
    }
}
