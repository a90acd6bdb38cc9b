package spacetow.mcap;

import java.io.Closeable;
import java.io.IOException;
import java.io.OutputStream;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;
import java.util.zip.CRC32;

/**
 * Writes an MCAP file to any {@link OutputStream}, front to back, without seeking.
 *
 * <p>Call {@link #writeHeader} first, then {@link #writeSchema}, {@link #writeChannel},
 * {@link #writeMessage}, {@link #writeAttachment} and {@link #writeMetadata} in any order that
 * writes each schema before the channels that use it and each channel before its messages; then
 * {@link #finish()} or {@link #close()}. The Chunk, MessageIndex, DataEnd, summary (Schema,
 * Channel, Statistics, ChunkIndex, AttachmentIndex, MetadataIndex, SummaryOffset) and Footer
 * records follow from the {@link McapWriterOptions}.
 *
 * <p>Deterministic: the same calls with the same options give the same bytes. Maps are written in
 * key order, message indexes in channel-id order; nothing about the library, the machine or the
 * clock goes into the file unless the caller puts it into the Header or a record.
 *
 * <p>{@link #finish()} completes the file and leaves the stream open; {@link #close()} completes
 * it (if not done yet) and closes the stream. Neither writes anything twice.
 *
 * <p>Chunked files: schemas, channels and messages go into the open chunk, which is written out
 * once its uncompressed records exceed the chunk size, on {@link #flush()}, before an attachment
 * or metadata record (so the file keeps the order of the calls), and at the end.
 *
 * <p>Not thread-safe: one thread writes at a time.
 */
public final class McapWriter implements Closeable {
    /** The eight bytes every MCAP file starts and ends with. */
    static final byte[] MAGIC = {(byte) 0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
    private static final int FLUSH_THRESHOLD = 1 << 16;

    private final OutputStream out;
    private final McapWriterOptions options;
    private final ByteSink pending = new ByteSink(FLUSH_THRESHOLD * 2);
    private final CRC32 dataCrc = new CRC32();
    private long flushedBytes;

    private final Map<Integer, Schema> schemas = new LinkedHashMap<>();
    private final Map<Integer, Channel> channels = new LinkedHashMap<>();
    private final OpenChunk chunk;
    private final List<ChunkIndex> chunkIndexes = new ArrayList<>();
    private final List<AttachmentIndex> attachmentIndexes = new ArrayList<>();
    private final List<MetadataIndex> metadataIndexes = new ArrayList<>();
    private final ChannelCounts channelCounts = new ChannelCounts();
    private long messageCount;
    private long messageStartTime;
    private long messageEndTime;
    private long attachmentCount;
    private long metadataCount;
    private long chunkCount;

    private boolean headerWritten;
    private boolean finished;
    private boolean closed;

    public McapWriter(OutputStream out, McapWriterOptions options) {
        this.out = Objects.requireNonNull(out, "out");
        this.options = Objects.requireNonNull(options, "options");
        this.chunk = options.chunked() ? new OpenChunk() : null;
    }

    /** Bytes written so far (the file offset of the next record once pending data is counted). */
    public long position() {
        return flushedBytes + pending.size();
    }

    /** Writes the magic and the Header record; must be the first call. */
    public void writeHeader(Header header) throws IOException {
        if (headerWritten) {
            throw new IllegalStateException("writeHeader called twice");
        }
        checkOpen();
        headerWritten = true;
        pending.bytes(MAGIC);
        emit(header);
    }

    /**
     * Writes a schema (id 1..65535). Writing the same schema again does nothing; a different
     * schema under a used id is rejected.
     */
    public void writeSchema(Schema schema) throws IOException {
        checkWritable();
        if (schema.id() == 0) {
            throw new IllegalArgumentException("schema id must be in 1..65535 but was 0 (0 means no schema)");
        }
        if (!register(schemas, schema.id(), schema, "schema")) {
            return;
        }
        emitDataRecord(schema);
    }

    /** Writes a channel; its schema must have been written (or be 0). Same rules for repeats as schemas. */
    public void writeChannel(Channel channel) throws IOException {
        checkWritable();
        if (channel.schemaId() != 0 && !schemas.containsKey(channel.schemaId())) {
            throw new IllegalArgumentException("channel " + channel.id() + " (" + channel.topic() + ") uses schema "
                    + channel.schemaId() + ", which has not been written");
        }
        if (!register(channels, channel.id(), channel, "channel")) {
            return;
        }
        channelCounts.add(channel.id());
        emitDataRecord(channel);
    }

    /** Writes a message on a channel written before. */
    public void writeMessage(Message message) throws IOException {
        writeMessage(message.channelId(), message.sequence(), message.logTime(), message.publishTime(), message.data(),
                0, message.data().length);
    }

    /**
     * Writes a message from its fields, as {@link #writeMessage(Message)} writes a {@link Message}
     * of them: the payload is {@code length} bytes of {@code data} from {@code offset}, copied
     * before this returns, so the caller may reuse {@code data}. Allocates nothing once the open
     * chunk and its index have grown, for a writer that sends many messages from one buffer.
     */
    public void writeMessage(int channelId, long sequence, long logTime, long publishTime, byte[] data, int offset,
            int length) throws IOException {
        checkWritable();
        if (!channelCounts.known(channelId)) {
            throw new IllegalArgumentException("message on channel " + channelId + ", which has not been written");
        }
        Fields.u32("sequence", sequence);
        Objects.checkFromIndexSize(offset, length, data.length);
        if (messageCount == 0 || Long.compareUnsigned(logTime, messageStartTime) < 0) {
            messageStartTime = logTime;
        }
        if (messageCount == 0 || Long.compareUnsigned(logTime, messageEndTime) > 0) {
            messageEndTime = logTime;
        }
        messageCount++;
        channelCounts.count(channelId);
        if (chunk == null) {
            RecordCodec.writeMessage(pending, channelId, sequence, logTime, publishTime, data, offset, length);
            flushPendingIfFull();
        } else {
            chunk.addMessage(channelId, sequence, logTime, publishTime, data, offset, length);
            closeChunkIfFull();
        }
    }

    /** Writes an attachment outside any chunk; its CRC is computed when the options ask for it. */
    public void writeAttachment(Attachment attachment) throws IOException {
        checkWritable();
        writeChunk();
        long offset = position();
        long length = emit(attachment);
        attachmentCount++;
        if (options.attachmentIndexes()) {
            attachmentIndexes.add(new AttachmentIndex(offset, length, attachment.logTime(), attachment.createTime(),
                    attachment.data().length, attachment.name(), attachment.mediaType()));
        }
    }

    /** Writes a Metadata record outside any chunk. */
    public void writeMetadata(Metadata metadata) throws IOException {
        checkWritable();
        writeChunk();
        long offset = position();
        long length = emit(metadata);
        metadataCount++;
        if (options.metadataIndexes()) {
            metadataIndexes.add(new MetadataIndex(offset, length, metadata.name()));
        }
    }

    /**
     * Writes out the open chunk (if any) and everything buffered, then flushes the stream. After a
     * crash, everything flushed is recoverable.
     */
    public void flush() throws IOException {
        checkWritable();
        writeChunk();
        flushPending();
        out.flush();
    }

    /** Completes the file (last chunk, DataEnd, summary, Footer, magic) and flushes; leaves the stream open. */
    public void finish() throws IOException {
        if (finished) {
            return;
        }
        checkWritable();
        writeChunk();               // open chunk => Chunk, MessageIndex records
        flushPending();             // every data byte counted in the data section CRC
        emit(new DataEnd(options.dataSectionCrc() ? dataCrc.getValue() : 0));
        finished = true;
        writeSummaryAndFooter();    // repeated schemas and channels, statistics, indexes => summary, Footer
        flushPending();
        out.flush();
    }

    /** Completes the file if {@link #finish()} was not called, then closes the stream. */
    @Override
    public void close() throws IOException {
        if (closed) {
            return;
        }
        try {
            if (headerWritten) {
                finish();
            }
        } finally {
            closed = true;
            out.close();
        }
    }

    private <T> boolean register(Map<Integer, T> known, int id, T record, String kind) {
        T previous = known.get(id);
        if (previous == null) {
            known.put(id, record);
            return true;
        }
        if (previous.equals(record)) {
            return false;
        }
        throw new IllegalArgumentException(kind + " id " + id + " already written as " + previous + ", now " + record);
    }

    private void emitDataRecord(McapRecord record) throws IOException {
        if (chunk == null) {
            emit(record);
        } else {
            chunk.add(record);
            closeChunkIfFull();
        }
    }

    private void closeChunkIfFull() throws IOException {
        if (chunk.size() > options.chunkSize()) {
            writeChunk();
        }
    }

    /** Writes the open chunk, then its MessageIndex records; remembers its ChunkIndex. */
    private void writeChunk() throws IOException {
        if (chunk == null || chunk.size() == 0) {
            return;
        }
        byte[] compressed = ChunkCodec.compress(options.compression(), options.compressionLevel(), chunk.records(),
                chunk.size());
        long crc = 0;
        if (options.chunkCrcs()) {
            CRC32 crc32 = new CRC32();
            crc32.update(chunk.records(), 0, chunk.size());
            crc = crc32.getValue();
        }
        long chunkStart = position();
        long chunkLength = emit(new Chunk(chunk.startTime(), chunk.endTime(), chunk.size(), crc,
                options.compression().wireName(), compressed));
        long indexStart = position();
        Map<Integer, Long> indexOffsets = new TreeMap<>();
        if (options.messageIndexes()) {
            for (MessageIndex index : chunk.messageIndexes()) {
                indexOffsets.put(index.channelId(), position());
                emit(index);
            }
        }
        chunkCount++;
        if (options.chunkIndexes()) {
            chunkIndexes.add(new ChunkIndex(chunk.startTime(), chunk.endTime(), chunkStart, chunkLength, indexOffsets,
                    position() - indexStart, options.compression().wireName(), compressed.length, chunk.size()));
        }
        chunk.reset();
    }

    /**
     * The summary section, in the group order the official writers use, then the Footer and the
     * closing magic. The summary is built in memory first because the Footer's CRC covers it.
     */
    private void writeSummaryAndFooter() throws IOException {
        SummarySection summary = new SummarySection(position());
        if (options.repeatSchemas()) {
            summary.group(Opcode.SCHEMA, new ArrayList<>(schemas.values()));
        }
        if (options.repeatChannels()) {
            summary.group(Opcode.CHANNEL, new ArrayList<>(channels.values()));
        }
        if (options.statistics()) {
            summary.group(Opcode.STATISTICS, List.of(statistics()));
        }
        summary.group(Opcode.CHUNK_INDEX, chunkIndexes);
        summary.group(Opcode.ATTACHMENT_INDEX, attachmentIndexes);
        summary.group(Opcode.METADATA_INDEX, metadataIndexes);
        long summaryStart = summary.isEmpty() ? 0 : summary.start;
        long summaryOffsetStart = options.summaryOffsets() ? summary.writeSummaryOffsets() : 0;
        long crc = options.summaryCrc() ? summary.crcWithFooter(summaryStart, summaryOffsetStart) : 0;
        pending.bytes(summary.bytes.array(), 0, summary.bytes.size());
        emit(new Footer(summaryStart, summaryOffsetStart, crc));
        pending.bytes(MAGIC);
    }

    /** The summary section being built: its records, and a SummaryOffset for each non-empty group. */
    private final class SummarySection {
        final long start;
        final ByteSink bytes = new ByteSink(1 << 12);
        final List<SummaryOffset> offsets = new ArrayList<>();

        SummarySection(long start) {
            this.start = start;
        }

        boolean isEmpty() {
            return bytes.size() == 0;
        }

        /** Appends a group of records of one opcode; an empty group is left out altogether. */
        void group(int opcode, List<? extends McapRecord> records) {
            if (records.isEmpty()) {
                return;
            }
            int groupStart = bytes.size();
            for (McapRecord record : records) {
                RecordCodec.write(bytes, record, options.padRecords(), true);
            }
            offsets.add(new SummaryOffset(opcode, start + groupStart, bytes.size() - groupStart));
        }

        /** Appends the SummaryOffset records; returns where they start, or 0 when there are none. */
        long writeSummaryOffsets() {
            if (offsets.isEmpty()) {
                return 0;
            }
            long offsetsStart = start + bytes.size();
            for (SummaryOffset offset : offsets) {
                RecordCodec.write(bytes, offset, options.padRecords(), true);
            }
            return offsetsStart;
        }

        /** CRC32 of the summary section followed by the Footer's opcode, length and two offsets. */
        long crcWithFooter(long summaryStart, long summaryOffsetStart) {
            ByteSink footerPrefix = new ByteSink(32);
            footerPrefix.u8(Opcode.FOOTER);
            footerPrefix.u64(20);
            footerPrefix.u64(summaryStart);
            footerPrefix.u64(summaryOffsetStart);
            CRC32 crc = new CRC32();
            crc.update(bytes.array(), 0, bytes.size());
            crc.update(footerPrefix.array(), 0, footerPrefix.size());
            return crc.getValue();
        }
    }

    private Statistics statistics() {
        return new Statistics(messageCount, schemas.size(), channels.size(), attachmentCount, metadataCount, chunkCount,
                messageStartTime, messageEndTime, channelCounts.nonZero());
    }

    /** Appends one record to the output and returns its length; flushes when enough has piled up. */
    private long emit(McapRecord record) throws IOException {
        long length = RecordCodec.write(pending, record, options.padRecords(), options.attachmentCrcs());
        flushPendingIfFull();
        return length;
    }

    private void flushPendingIfFull() throws IOException {
        if (pending.size() >= FLUSH_THRESHOLD) {
            flushPending();
        }
    }

    private void flushPending() throws IOException {
        if (pending.size() == 0) {
            return;
        }
        if (!finished) {
            dataCrc.update(pending.array(), 0, pending.size());
        }
        out.write(pending.array(), 0, pending.size());
        flushedBytes += pending.size();
        pending.reset();
    }

    private void checkOpen() {
        if (closed) {
            throw new IllegalStateException("writer is closed");
        }
    }

    private void checkWritable() {
        checkOpen();
        if (!headerWritten) {
            throw new IllegalStateException("writeHeader must be the first call");
        }
        if (finished) {
            throw new IllegalStateException("file is already finished");
        }
    }
}
