package spacetow.mcap;

import java.util.Collections;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * What the summary section of a file says (or, for a file without one, what a scan of its data
 * section found): schemas and channels by id, statistics ({@code null} when absent) and the indexes.
 */
public record Summary(Map<Integer, Schema> schemas, Map<Integer, Channel> channels, Statistics statistics,
        List<ChunkIndex> chunkIndexes, List<AttachmentIndex> attachmentIndexes, List<MetadataIndex> metadataIndexes,
        List<SummaryOffset> summaryOffsets) {
    public Summary {
        // Sorted by id so that iteration order is the same on every run.
        schemas = Collections.unmodifiableMap(new TreeMap<>(schemas));
        channels = Collections.unmodifiableMap(new TreeMap<>(channels));
        chunkIndexes = List.copyOf(chunkIndexes);
        attachmentIndexes = List.copyOf(attachmentIndexes);
        metadataIndexes = List.copyOf(metadataIndexes);
        summaryOffsets = List.copyOf(summaryOffsets);
    }
}
