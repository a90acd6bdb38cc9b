package spacetow.mcap;

/**
 * How the readers read.
 *
 * <p>{@code maxChunkBytes} bounds what one file can make a reader hold: no chunk may expand to
 * more than this many bytes (its stated {@code uncompressed_size} is checked before anything is
 * allocated, and decompression stops as soon as the output would pass it), and no record may be
 * longer than {@link #maxRecordBytes()}. A reader therefore holds at most a few times this much
 * per file at once (the compressed record, its expansion and the records parsed from it), plus the
 * summary section and indexes. Ours and the official writers close a chunk at a few MiB, so only
 * an unusual writer (or a hostile file) makes larger ones.
 *
 * @param validateCrcs check every non-zero CRC (data section, chunks, attachments, summary)
 * @param expandChunks return the records inside each chunk in place of the Chunk record
 *     ({@link McapStreamReader} only)
 * @param maxChunkBytes the largest uncompressed chunk accepted, in 1..{@link #MAX_CHUNK_BYTES}
 */
public record ReadOptions(boolean validateCrcs, boolean expandChunks, long maxChunkBytes) {
    /** The default chunk limit: 64 MiB, 64 times the chunk size our writer closes chunks at. */
    public static final long DEFAULT_MAX_CHUNK_BYTES = 64L << 20;
    /** The highest chunk limit: the largest array Java can hold. */
    public static final long MAX_CHUNK_BYTES = ChunkCodec.MAX_CHUNK;

    public ReadOptions {
        if (maxChunkBytes < 1 || maxChunkBytes > MAX_CHUNK_BYTES) {
            throw new IllegalArgumentException("maxChunkBytes must be in 1.." + MAX_CHUNK_BYTES + " but was "
                    + maxChunkBytes);
        }
    }

    /** These flags with the default chunk limit. */
    public ReadOptions(boolean validateCrcs, boolean expandChunks) {
        this(validateCrcs, expandChunks, DEFAULT_MAX_CHUNK_BYTES);
    }

    /** CRCs checked, chunks expanded, the default chunk limit. */
    public static ReadOptions defaults() {
        return new ReadOptions(true, true);
    }

    /** These options with another chunk limit. */
    public ReadOptions withMaxChunkBytes(long bytes) {
        return new ReadOptions(validateCrcs, expandChunks, bytes);
    }

    /**
     * The longest record accepted: a chunk of the largest size plus what compression can add
     * to incompressible data (lz4 and zstd both stay under 1/128 of it) and 64 KiB for the
     * chunk's other fields. Other records (attachments, schemas) share the bound.
     */
    public long maxRecordBytes() {
        return Math.min(McapStreamReader.MAX_RECORD, maxChunkBytes + maxChunkBytes / 128 + (64 << 10));
    }
}
