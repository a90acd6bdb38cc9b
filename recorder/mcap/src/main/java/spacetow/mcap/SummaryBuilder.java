package spacetow.mcap;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Sorts summary records by kind, and collects the schemas and channels met while scanning; the
 * indexed reader builds its {@link Summary} with it and the doctor checks the lists it gathers.
 */
final class SummaryBuilder {
    final Map<Integer, Schema> schemas = new LinkedHashMap<>();
    final Map<Integer, Channel> channels = new LinkedHashMap<>();
    Statistics statistics;
    final List<ChunkIndex> chunkIndexes = new ArrayList<>();
    final List<AttachmentIndex> attachmentIndexes = new ArrayList<>();
    final List<MetadataIndex> metadataIndexes = new ArrayList<>();
    final List<SummaryOffset> summaryOffsets = new ArrayList<>();

    void add(McapRecord record) {
        if (record instanceof Statistics s) {
            statistics = s;
        } else if (record instanceof ChunkIndex c) {
            chunkIndexes.add(c);
        } else if (record instanceof AttachmentIndex a) {
            attachmentIndexes.add(a);
        } else if (record instanceof MetadataIndex m) {
            metadataIndexes.add(m);
        } else if (record instanceof SummaryOffset s) {
            summaryOffsets.add(s);
        } else {
            learn(record);
        }
    }

    void learn(McapRecord record) {
        if (record instanceof Schema s) {
            schemas.putIfAbsent(s.id(), s);
        } else if (record instanceof Channel c) {
            channels.putIfAbsent(c.id(), c);
        }
    }

    Summary build() {
        return new Summary(schemas, channels, statistics, chunkIndexes, attachmentIndexes, metadataIndexes,
                summaryOffsets);
    }
}
