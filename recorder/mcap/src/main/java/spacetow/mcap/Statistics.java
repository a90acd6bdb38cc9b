package spacetow.mcap;

import java.util.Map;

/** Counts over the whole file, and the log-time range of its messages (both 0 when there are none). */
public record Statistics(long messageCount, int schemaCount, long channelCount, long attachmentCount,
        long metadataCount, long chunkCount, long messageStartTime, long messageEndTime,
        Map<Integer, Long> channelMessageCounts) implements McapRecord {
    public Statistics {
        Fields.u16("schemaCount", schemaCount);
        Fields.u32("channelCount", channelCount);
        Fields.u32("attachmentCount", attachmentCount);
        Fields.u32("metadataCount", metadataCount);
        Fields.u32("chunkCount", chunkCount);
        channelMessageCounts = Fields.map("channelMessageCounts", channelMessageCounts);
    }

    @Override
    public int opcode() {
        return Opcode.STATISTICS;
    }
}
