package spacetow.mcap;

/** Where the summary's group of records with opcode {@code groupOpcode} starts, and its length in bytes. */
public record SummaryOffset(int groupOpcode, long groupStart, long groupLength) implements McapRecord {
    public SummaryOffset {
        if (groupOpcode < 0 || groupOpcode > 0xFF) {
            throw new IllegalArgumentException("groupOpcode must be in 0..255 but was " + groupOpcode);
        }
    }

    @Override
    public int opcode() {
        return Opcode.SUMMARY_OFFSET;
    }
}
