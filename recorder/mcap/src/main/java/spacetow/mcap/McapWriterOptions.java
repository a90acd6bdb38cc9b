package spacetow.mcap;

/**
 * What {@link McapWriter} writes. Build with {@link #builder()}; every option defaults to the
 * fullest file: chunked (1 MiB chunks), zstd level 3, every CRC, every index, statistics, summary
 * offsets, schemas and channels repeated in the summary.
 *
 * @param chunked group schemas, channels and messages into Chunk records
 * @param chunkSize a chunk is closed once its uncompressed records exceed this many bytes
 * @param compression chunk compression
 * @param compressionLevel zstd level (1..22), or for lz4 0 = fast and 1..17 = high compression
 * @param dataSectionCrc write the CRC of the data section into DataEnd
 * @param chunkCrcs write the CRC of each chunk's uncompressed records
 * @param attachmentCrcs write the CRC of each attachment
 * @param summaryCrc write the CRC of the summary section into the Footer
 * @param messageIndexes write a MessageIndex record per channel after each chunk
 * @param chunkIndexes write a ChunkIndex per chunk into the summary
 * @param attachmentIndexes write an AttachmentIndex per attachment into the summary
 * @param metadataIndexes write a MetadataIndex per Metadata record into the summary
 * @param statistics write a Statistics record into the summary
 * @param summaryOffsets write a SummaryOffset per non-empty summary group
 * @param repeatSchemas repeat every schema in the summary
 * @param repeatChannels repeat every channel in the summary
 * @param padRecords append three filler bytes to every record type that may carry them; only for
 *     producing the conformance suite's "pad" variants, which test that readers skip such bytes
 */
public record McapWriterOptions(boolean chunked, long chunkSize, Compression compression, int compressionLevel,
        boolean dataSectionCrc, boolean chunkCrcs, boolean attachmentCrcs, boolean summaryCrc,
        boolean messageIndexes, boolean chunkIndexes, boolean attachmentIndexes, boolean metadataIndexes,
        boolean statistics, boolean summaryOffsets, boolean repeatSchemas, boolean repeatChannels,
        boolean padRecords) {
    /** Default chunk size: 1 MiB. */
    public static final long DEFAULT_CHUNK_SIZE = 1L << 20;
    /** Default zstd level. */
    public static final int DEFAULT_ZSTD_LEVEL = 3;

    public McapWriterOptions {
        if (chunkSize < 1 || chunkSize > ChunkCodec.MAX_CHUNK) {
            throw new IllegalArgumentException("chunkSize must be in 1.." + ChunkCodec.MAX_CHUNK + " but was " + chunkSize);
        }
        if (compression == null) {
            throw new IllegalArgumentException("compression must not be null");
        }
        if (compression == Compression.ZSTD && (compressionLevel < -7 || compressionLevel > 22)) {
            throw new IllegalArgumentException("zstd compressionLevel must be in -7..22 but was " + compressionLevel);
        }
        if (compression == Compression.LZ4 && (compressionLevel < 0 || compressionLevel > 17)) {
            throw new IllegalArgumentException("lz4 compressionLevel must be in 0..17 but was " + compressionLevel);
        }
    }

    /** The defaults: see the class comment. */
    public static McapWriterOptions defaults() {
        return builder().build();
    }

    public static Builder builder() {
        return new Builder();
    }

    /** A builder starting from these options. */
    public Builder toBuilder() {
        Builder b = new Builder();
        b.chunked = chunked;
        b.chunkSize = chunkSize;
        b.compression = compression;
        b.compressionLevel = compressionLevel;
        b.dataSectionCrc = dataSectionCrc;
        b.chunkCrcs = chunkCrcs;
        b.attachmentCrcs = attachmentCrcs;
        b.summaryCrc = summaryCrc;
        b.messageIndexes = messageIndexes;
        b.chunkIndexes = chunkIndexes;
        b.attachmentIndexes = attachmentIndexes;
        b.metadataIndexes = metadataIndexes;
        b.statistics = statistics;
        b.summaryOffsets = summaryOffsets;
        b.repeatSchemas = repeatSchemas;
        b.repeatChannels = repeatChannels;
        b.padRecords = padRecords;
        return b;
    }

    /** Builder for {@link McapWriterOptions}; setters return the builder. */
    public static final class Builder {
        private boolean chunked = true;
        private long chunkSize = DEFAULT_CHUNK_SIZE;
        private Compression compression = Compression.ZSTD;
        private Integer compressionLevel;
        private boolean dataSectionCrc = true;
        private boolean chunkCrcs = true;
        private boolean attachmentCrcs = true;
        private boolean summaryCrc = true;
        private boolean messageIndexes = true;
        private boolean chunkIndexes = true;
        private boolean attachmentIndexes = true;
        private boolean metadataIndexes = true;
        private boolean statistics = true;
        private boolean summaryOffsets = true;
        private boolean repeatSchemas = true;
        private boolean repeatChannels = true;
        private boolean padRecords;

        private Builder() {
        }

        public Builder chunked(boolean value) {
            chunked = value;
            return this;
        }

        public Builder chunkSize(long bytes) {
            chunkSize = bytes;
            return this;
        }

        /** Sets the compression with its default level (zstd 3, lz4 fast). */
        public Builder compression(Compression value) {
            compression = value;
            compressionLevel = null;
            return this;
        }

        public Builder compression(Compression value, int level) {
            compression = value;
            compressionLevel = level;
            return this;
        }

        /** Turns every CRC on or off at once. */
        public Builder crcs(boolean value) {
            dataSectionCrc = value;
            chunkCrcs = value;
            attachmentCrcs = value;
            summaryCrc = value;
            return this;
        }

        public Builder dataSectionCrc(boolean value) {
            dataSectionCrc = value;
            return this;
        }

        public Builder chunkCrcs(boolean value) {
            chunkCrcs = value;
            return this;
        }

        public Builder attachmentCrcs(boolean value) {
            attachmentCrcs = value;
            return this;
        }

        public Builder summaryCrc(boolean value) {
            summaryCrc = value;
            return this;
        }

        /** Turns every index (message, chunk, attachment, metadata) on or off at once. */
        public Builder indexes(boolean value) {
            messageIndexes = value;
            chunkIndexes = value;
            attachmentIndexes = value;
            metadataIndexes = value;
            return this;
        }

        public Builder messageIndexes(boolean value) {
            messageIndexes = value;
            return this;
        }

        public Builder chunkIndexes(boolean value) {
            chunkIndexes = value;
            return this;
        }

        public Builder attachmentIndexes(boolean value) {
            attachmentIndexes = value;
            return this;
        }

        public Builder metadataIndexes(boolean value) {
            metadataIndexes = value;
            return this;
        }

        public Builder statistics(boolean value) {
            statistics = value;
            return this;
        }

        public Builder summaryOffsets(boolean value) {
            summaryOffsets = value;
            return this;
        }

        public Builder repeatSchemas(boolean value) {
            repeatSchemas = value;
            return this;
        }

        public Builder repeatChannels(boolean value) {
            repeatChannels = value;
            return this;
        }

        public Builder padRecords(boolean value) {
            padRecords = value;
            return this;
        }

        public McapWriterOptions build() {
            int level = compressionLevel != null ? compressionLevel
                    : compression == Compression.ZSTD ? DEFAULT_ZSTD_LEVEL : 0;
            return new McapWriterOptions(chunked, chunkSize, compression, level, dataSectionCrc, chunkCrcs,
                    attachmentCrcs, summaryCrc, messageIndexes, chunkIndexes, attachmentIndexes, metadataIndexes,
                    statistics, summaryOffsets, repeatSchemas, repeatChannels, padRecords);
        }
    }
}
