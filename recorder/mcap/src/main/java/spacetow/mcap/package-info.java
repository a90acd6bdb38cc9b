/**
 * MCAP, written from the specification: every record type, a streaming writer, a streamed and an
 * indexed reader, a doctor and a recovery tool. Imports nothing from the rest of the project.
 *
 * <ul>
 *   <li>{@link spacetow.mcap.McapWriter} with {@link spacetow.mcap.McapWriterOptions}: one method
 *       per data record (Header, Schema, Channel, Message, Attachment, Metadata); chunks, message
 *       indexes, DataEnd, summary and Footer follow from the options. Same input, same bytes.</li>
 *   <li>{@link spacetow.mcap.McapStreamReader}: every record in file order from any stream, chunks
 *       expanded, every CRC checked, trailing bytes inside records skipped.</li>
 *   <li>{@link spacetow.mcap.McapIndexedReader}: summary, statistics, and messages by topic and
 *       time range through the chunk and message indexes
 *       ({@link spacetow.mcap.MessageQuery}, {@link spacetow.mcap.MessageCursor}).</li>
 *   <li>{@link spacetow.mcap.McapDoctor} lists every problem of a file;
 *       {@link spacetow.mcap.McapRecovery} writes every intact record of a damaged file to a new one.</li>
 * </ul>
 *
 * <p>Every malformation any reader meets is a {@link spacetow.mcap.McapFormatException} carrying
 * the offset, record type, and what was expected against what was found. Lengths from the file
 * are checked against the bytes that really exist before anything is allocated.
 *
 * <p>Record layouts (all little-endian; strings and byte arrays are uint32-length-prefixed unless
 * noted) live in {@code RecordCodec}; {@code docs/mcap.md} is the user guide.
 */
package spacetow.mcap;
