package spacetow.mcap;

/**
 * How {@link McapStreamReader} reads.
 *
 * @param validateCrcs check every non-zero CRC (data section, chunks, attachments, summary)
 * @param expandChunks return the records inside each chunk in place of the Chunk record
 */
public record ReadOptions(boolean validateCrcs, boolean expandChunks) {
    /** CRCs checked, chunks expanded. */
    public static ReadOptions defaults() {
        return new ReadOptions(true, true);
    }
}
