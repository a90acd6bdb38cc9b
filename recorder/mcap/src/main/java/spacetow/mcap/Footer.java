package spacetow.mcap;

/**
 * The last record: where the summary section starts (0: no summary), where its summary offsets
 * start (0: none), and the CRC32 of the summary section plus this record's leading fields (0: not
 * computed).
 */
public record Footer(long summaryStart, long summaryOffsetStart, long summaryCrc) implements McapRecord {
    public Footer {
        Fields.u32("summaryCrc", summaryCrc);
    }

    @Override
    public int opcode() {
        return Opcode.FOOTER;
    }
}
