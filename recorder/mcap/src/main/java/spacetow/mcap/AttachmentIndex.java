package spacetow.mcap;

/** Summary entry for one attachment: where its record is, how long it is, and its descriptive fields. */
public record AttachmentIndex(long offset, long length, long logTime, long createTime, long dataSize, String name,
        String mediaType) implements McapRecord {
    public AttachmentIndex {
        Fields.text("name", name);
        Fields.text("mediaType", mediaType);
    }

    @Override
    public int opcode() {
        return Opcode.ATTACHMENT_INDEX;
    }
}
