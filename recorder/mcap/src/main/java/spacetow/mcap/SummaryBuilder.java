package spacetow.mcap;

import java.util.ArrayList;
import java.util.List;

/**
 * Sorts summary records by kind, and collects the schemas and channels met while scanning
 * (refusing a conflicting redefinition, see {@link Definitions}); the indexed reader builds its
 * {@link Summary} with it and the doctor checks the index lists it gathers.
 */
final class SummaryBuilder {
    final Definitions definitions = new Definitions();
    Statistics statistics;
    final List<ChunkIndex> chunkIndexes = new ArrayList<>();
    final List<AttachmentIndex> attachmentIndexes = new ArrayList<>();
    final List<MetadataIndex> metadataIndexes = new ArrayList<>();
    final List<SummaryOffset> summaryOffsets = new ArrayList<>();

    /** Sorts one summary record found at {@code offset}; a Schema or Channel is learned. */
    void add(McapRecord record, long offset) throws McapFormatException {
        if (!addIndexRecord(record)) {
            definitions.learn(record, offset);
        }
    }

    /** Sorts a Statistics, index or summary-offset record; false, and nothing kept, for any other. */
    boolean addIndexRecord(McapRecord record) {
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
            return false;
        }
        return true;
    }

    Summary build() {
        return new Summary(definitions.schemas(), definitions.channels(), statistics, chunkIndexes, attachmentIndexes,
                metadataIndexes, summaryOffsets);
    }
}
