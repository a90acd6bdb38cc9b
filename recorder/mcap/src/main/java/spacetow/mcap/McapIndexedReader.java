package spacetow.mcap;

import java.io.Closeable;
import java.io.IOException;
import java.nio.channels.Channels;
import java.nio.channels.SeekableByteChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HexFormat;
import java.util.List;
import java.util.Map;
import java.util.zip.CRC32;

/**
 * Random-access reader: opens a file from its end (magic, Footer, summary section), then reads
 * messages by topic and time range through the chunk indexes and message indexes, touching only
 * the chunks that can hold matching messages.
 *
 * <p>A file without a summary, or whose summary lacks chunk indexes or channels, is scanned once
 * on opening to build the same information, so every valid file can be queried. Every CRC met
 * (summary, chunks, attachments) is checked; every offset and length from the file is checked
 * against the file's size before anything is read or allocated. Malformations raise
 * {@link McapFormatException}. {@link #close()} closes the channel.
 */
public final class McapIndexedReader implements Closeable {
    private static final int FOOTER_RECORD = RecordCodec.RECORD_PREFIX + 20;

    private final SeekableSource source;
    private final Header header;
    private final Footer footer;
    private final Summary summary;
    /** The summary's schemas and channels, and those met since in the chunks read: redefinitions are refused. */
    private final Definitions definitions;
    /** Where the messages outside any chunk (unchunked files) are, found by the opening scan. */
    private final List<IndexedMessage> looseMessages;
    /** Chunks read and decompressed by this reader's cursors so far ({@link #chunksRead()}). */
    private long chunksRead;

    private McapIndexedReader(SeekableSource source, Header header, Footer footer, Summary summary,
            Definitions definitions, List<IndexedMessage> looseMessages) {
        this.definitions = definitions;
        this.source = source;
        this.header = header;
        this.footer = footer;
        this.summary = summary;
        this.looseMessages = looseMessages;
    }

    /** Opens a file for reading with {@link ReadOptions#defaults()}. */
    public static McapIndexedReader open(Path path) throws IOException {
        return open(path, ReadOptions.defaults());
    }

    /** Opens a file for reading within the limits of {@code options} (CRCs are always checked). */
    public static McapIndexedReader open(Path path, ReadOptions options) throws IOException {
        SeekableByteChannel channel = Files.newByteChannel(path);
        try {
            return open(channel, options);
        } catch (IOException | RuntimeException e) {
            channel.close();
            throw e;
        }
    }

    /** Reads the file's header, footer and summary from {@code channel}, which this reader then owns. */
    public static McapIndexedReader open(SeekableByteChannel channel) throws IOException {
        return open(channel, ReadOptions.defaults());
    }

    /** As {@link #open(SeekableByteChannel)}, within the limits of {@code options}. */
    public static McapIndexedReader open(SeekableByteChannel channel, ReadOptions options) throws IOException {
        SeekableSource source = new SeekableSource(channel, options);
        long size = source.size();
        long minimum = 2L * McapWriter.MAGIC.length + RecordCodec.RECORD_PREFIX + FOOTER_RECORD;
        if (size < minimum) {
            throw new McapFormatException("file too short", 0, "file", "at least " + minimum + " bytes", size + " bytes");
        }
        checkMagic(source, 0, "opening magic");
        checkMagic(source, size - McapWriter.MAGIC.length, "closing magic");
        long footerOffset = size - McapWriter.MAGIC.length - FOOTER_RECORD;
        Footer footer = (Footer) source.readRecord(footerOffset, Opcode.FOOTER, "the Footer ends the file").record();
        Header header = (Header) source.readRecord(McapWriter.MAGIC.length, Opcode.HEADER, "the Header starts the file")
                .record();
        SummaryBuilder builder = new SummaryBuilder();
        if (footer.summaryStart() != 0) {
            readSummarySection(source, footer, footerOffset, builder);
        }
        List<IndexedMessage> loose = new ArrayList<>();
        boolean needScan = builder.chunkIndexes.isEmpty() || builder.definitions.channels().isEmpty();
        if (needScan) {
            scanDataSection(source, builder, loose);
        }
        return new McapIndexedReader(source, header, footer, builder.build(), builder.definitions, loose);
    }

    public Header header() {
        return header;
    }

    public Footer footer() {
        return footer;
    }

    /** Schemas, channels, statistics and indexes. */
    public Summary summary() {
        return summary;
    }

    /** The Statistics record, or {@code null} when the file has none. */
    public Statistics statistics() {
        return summary.statistics();
    }

    /** A cursor over the matching messages in log-time order (ties: file order). */
    public MessageCursor messages(MessageQuery query) {
        return new MessageCursor(this, query);
    }

    /**
     * How many chunks this reader's cursors have read and decompressed so far: what a query costs,
     * so that a reader of a part of a file can show it read only the chunks it needed.
     */
    public long chunksRead() {
        return chunksRead;
    }

    /** A cursor is about to read and decompress a chunk. */
    void countChunkRead() {
        chunksRead++;
    }

    /** Every matching message, in log-time order. */
    public List<MessageView> readMessages(MessageQuery query) throws IOException {
        List<MessageView> out = new ArrayList<>();
        MessageCursor cursor = messages(query);
        for (MessageView view = cursor.next(); view != null; view = cursor.next()) {
            out.add(view);
        }
        return out;
    }

    /** The attachment an index entry points at; checks that it is one and that its CRC holds. */
    public Attachment readAttachment(AttachmentIndex index) throws IOException {
        SeekableSource.Located located = source.readRecord(index.offset(), Opcode.ATTACHMENT, "AttachmentIndex offset");
        checkLength(located, index.length(), "AttachmentIndex");
        return (Attachment) located.record();
    }

    /** The Metadata record an index entry points at. */
    public Metadata readMetadata(MetadataIndex index) throws IOException {
        SeekableSource.Located located = source.readRecord(index.offset(), Opcode.METADATA, "MetadataIndex offset");
        checkLength(located, index.length(), "MetadataIndex");
        return (Metadata) located.record();
    }

    @Override
    public void close() throws IOException {
        source.channel().close();
    }

    SeekableSource source() {
        return source;
    }

    Definitions definitions() {
        return definitions;
    }

    List<IndexedMessage> looseMessages() {
        return looseMessages;
    }

    static void checkLength(SeekableSource.Located located, long expected, String index) throws McapFormatException {
        if (located.length() != expected) {
            throw new McapFormatException(index + " length disagrees with the record", located.offset(),
                    Opcode.name(located.opcode()), "length " + expected, "length " + located.length());
        }
    }

    private static void checkMagic(SeekableSource source, long offset, String what) throws IOException {
        byte[] magic = source.read(offset, McapWriter.MAGIC.length, "file", what);
        if (!Arrays.equals(magic, McapWriter.MAGIC)) {
            throw new McapFormatException("bad " + what, offset, "file", HexFormat.of().formatHex(McapWriter.MAGIC),
                    HexFormat.of().formatHex(magic));
        }
    }

    /** Reads the summary section [summary_start, Footer), checks its CRC, and collects its records. */
    private static void readSummarySection(SeekableSource source, Footer footer, long footerOffset,
            SummaryBuilder builder) throws IOException {
        long start = footer.summaryStart();
        if (Long.compareUnsigned(start, McapWriter.MAGIC.length) < 0 || Long.compareUnsigned(start, footerOffset) > 0) {
            throw new McapFormatException("summary_start outside the file", footerOffset, "Footer",
                    "an offset in " + McapWriter.MAGIC.length + ".." + footerOffset, Long.toUnsignedString(start));
        }
        byte[] section = source.read(start, footerOffset - start, "Footer", "summary section");
        if (footer.summaryCrc() != 0) {
            byte[] footerBytes = source.read(footerOffset, RecordCodec.RECORD_PREFIX + 16, "Footer", "Footer fields");
            CRC32 crc = new CRC32();
            crc.update(section);
            crc.update(footerBytes);
            if (crc.getValue() != footer.summaryCrc()) {
                throw new McapFormatException("CRC mismatch", footerOffset, "Footer", "summary_crc " + footer.summaryCrc(),
                        "crc " + crc.getValue() + " of the summary section");
            }
        }
        int position = 0;
        while (position < section.length) {
            long offset = start + position;
            ByteSource prefix = new ByteSource(section, position, section.length, offset, "summary record");
            int opcode = prefix.u8("opcode");
            long length = prefix.u64("length");
            if (Long.compareUnsigned(length, prefix.remaining()) > 0) {
                throw new McapFormatException("truncated record in the summary section", offset, Opcode.name(opcode),
                        Long.toUnsignedString(length) + " bytes", prefix.remaining() + " bytes before the Footer");
            }
            int bodyStart = prefix.position();
            if (Opcode.isKnown(opcode)) {
                builder.add(RecordCodec.decode(opcode,
                        new ByteSource(section, bodyStart, bodyStart + (int) length, offset, Opcode.name(opcode)), true),
                        offset);
            }
            position = bodyStart + (int) length;
        }
    }

    /**
     * For files without (complete) indexes: streams the data section once, learning schemas and
     * channels, building a ChunkIndex per chunk and noting every message outside chunks.
     */
    private static void scanDataSection(SeekableSource source, SummaryBuilder builder, List<IndexedMessage> loose)
            throws IOException {
        source.channel().position(0);
        McapStreamReader reader = new McapStreamReader(Channels.newInputStream(source.channel()),
                new ReadOptions(true, false, source.maxChunkBytes()));
        List<ChunkIndex> scanned = new ArrayList<>();
        List<AttachmentIndex> attachments = new ArrayList<>();
        List<MetadataIndex> metadata = new ArrayList<>();
        for (McapRecord record = reader.next(); record != null; record = reader.next()) {
            if (record instanceof DataEnd) {
                break;
            }
            long offset = reader.recordOffset();
            if (record instanceof Chunk chunk) {
                byte[] records = ChunkCodec.decompress(chunk, offset, true, source.maxChunkBytes());
                for (ChunkContents.Entry entry : ChunkContents.parse(records, offset, true)) {
                    builder.definitions.learn(entry.record(), offset);
                }
                scanned.add(new ChunkIndex(chunk.messageStartTime(), chunk.messageEndTime(), offset,
                        reader.position() - offset, Map.of(), 0, chunk.compression(), chunk.records().length,
                        chunk.uncompressedSize()));
            } else if (record instanceof Message message) {
                loose.add(new IndexedMessage(message.logTime(), message.channelId(), offset));
            } else if (record instanceof Attachment a) {
                attachments.add(new AttachmentIndex(offset, reader.position() - offset, a.logTime(), a.createTime(),
                        a.data().length, a.name(), a.mediaType()));
            } else if (record instanceof Metadata m) {
                metadata.add(new MetadataIndex(offset, reader.position() - offset, m.name()));
            } else {
                builder.definitions.learn(record, offset);
            }
        }
        // Keep what the summary had; fill in only the indexes it lacked.
        if (builder.chunkIndexes.isEmpty()) {
            builder.chunkIndexes.addAll(scanned);
        }
        if (builder.attachmentIndexes.isEmpty()) {
            builder.attachmentIndexes.addAll(attachments);
        }
        if (builder.metadataIndexes.isEmpty()) {
            builder.metadataIndexes.addAll(metadata);
        }
    }

    /**
     * A message found outside chunks: enough to filter and order it; the message itself is read
     * again from {@code offset} when it is returned, so a scan holds 16 bytes per message, not its data.
     */
    record IndexedMessage(long logTime, int channelId, long offset) {
    }

}
