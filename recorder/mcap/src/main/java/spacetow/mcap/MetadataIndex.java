package spacetow.mcap;

/** Summary entry for one Metadata record: where it is, how long it is, its name. */
public record MetadataIndex(long offset, long length, String name) implements McapRecord {
    public MetadataIndex {
        Fields.text("name", name);
    }

    @Override
    public int opcode() {
        return Opcode.METADATA_INDEX;
    }
}
