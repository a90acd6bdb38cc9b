package spacetow.mcap;

import java.util.Map;

/**
 * Summary entry for one chunk: its time range, where the Chunk record starts and how long it is,
 * where each channel's MessageIndex record starts, the total length of those records, and the
 * chunk's compression and sizes.
 */
public record ChunkIndex(long messageStartTime, long messageEndTime, long chunkStartOffset, long chunkLength,
        Map<Integer, Long> messageIndexOffsets, long messageIndexLength, String compression, long compressedSize,
        long uncompressedSize) implements McapRecord {
    public ChunkIndex {
        messageIndexOffsets = Fields.map("messageIndexOffsets", messageIndexOffsets);
        Fields.text("compression", compression);
    }

    @Override
    public int opcode() {
        return Opcode.CHUNK_INDEX;
    }
}
