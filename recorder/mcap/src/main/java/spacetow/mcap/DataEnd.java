package spacetow.mcap;

/** Ends the data section; carries the CRC32 of every byte before it (0: not computed). */
public record DataEnd(long dataSectionCrc) implements McapRecord {
    public DataEnd {
        Fields.u32("dataSectionCrc", dataSectionCrc);
    }

    @Override
    public int opcode() {
        return Opcode.DATA_END;
    }
}
