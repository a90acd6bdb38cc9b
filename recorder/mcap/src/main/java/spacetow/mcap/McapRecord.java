package spacetow.mcap;

/**
 * One MCAP record. Integer fields hold the file's unsigned values: uint16 and uint32 fields fit
 * in {@code int} and {@code long} exactly; uint64 fields are stored in a {@code long} and must be
 * read as unsigned ({@link Long#toUnsignedString(long)}, {@link Long#compareUnsigned(long, long)}).
 * Byte arrays are not copied: treat them as read-only.
 */
public sealed interface McapRecord
        permits Header, Footer, Schema, Channel, Message, Chunk, MessageIndex, ChunkIndex, Attachment,
                AttachmentIndex, Statistics, Metadata, MetadataIndex, SummaryOffset, DataEnd {
    /** The record's opcode, one of the {@link Opcode} constants. */
    int opcode();
}
