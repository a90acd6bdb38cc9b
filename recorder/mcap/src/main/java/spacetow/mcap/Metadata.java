package spacetow.mcap;

import java.util.Map;

/** A named set of key-value strings describing the recording. */
public record Metadata(String name, Map<String, String> metadata) implements McapRecord {
    public Metadata {
        Fields.text("name", name);
        metadata = Fields.map("metadata", metadata);
    }

    @Override
    public int opcode() {
        return Opcode.METADATA;
    }
}
