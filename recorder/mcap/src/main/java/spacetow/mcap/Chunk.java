package spacetow.mcap;

/**
 * A chunk: a run of Schema, Channel and Message records stored together, compressed with
 * {@code compression} ("", "lz4" or "zstd"). {@code uncompressedCrc} is the CRC32 of the
 * uncompressed records (0: not computed).
 */
public record Chunk(long messageStartTime, long messageEndTime, long uncompressedSize, long uncompressedCrc,
        String compression, byte[] records) implements McapRecord {
    public Chunk {
        Fields.u32("uncompressedCrc", uncompressedCrc);
        Fields.text("compression", compression);
        Fields.bytes("records", records);
    }

    @Override
    public int opcode() {
        return Opcode.CHUNK;
    }

    @Override
    public String toString() {
        return "Chunk[start=" + Long.toUnsignedString(messageStartTime) + ", end=" + Long.toUnsignedString(messageEndTime)
                + ", uncompressedSize=" + uncompressedSize + ", compression=" + compression + ", records=" + records.length
                + " bytes]";
    }
}
