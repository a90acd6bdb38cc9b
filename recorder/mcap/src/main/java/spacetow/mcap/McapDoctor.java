package spacetow.mcap;

import java.io.IOException;
import java.nio.channels.SeekableByteChannel;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.zip.CRC32;

/**
 * Checks a whole file and lists every problem instead of stopping at the first: magics, record
 * framing, Header first, every CRC (data section, chunks, attachments, summary), chunk contents,
 * that messages use known channels and lie in their chunk's time range, that channels use known
 * schemas, that message indexes follow their chunk and point at the right messages, that every
 * index entry (chunk, attachment, metadata) matches the record it points at, that the summary's
 * schemas and channels match the data section, that statistics match the counts, and that the
 * summary offsets and Footer point where they should.
 */
public final class McapDoctor {
    private final SeekableSource source;
    private final List<String> problems = new ArrayList<>();
    private final CRC32 dataCrc = new CRC32();

    private final Map<Integer, Schema> schemas = new LinkedHashMap<>();
    private final Map<Integer, Channel> channels = new LinkedHashMap<>();
    private final Map<Integer, Long> messageCounts = new TreeMap<>();
    private final Map<Long, ChunkSeen> chunks = new LinkedHashMap<>();
    private final Map<Long, AttachmentSeen> attachments = new LinkedHashMap<>();
    private final Map<Long, SeekableSource.Located> metadata = new LinkedHashMap<>();
    private final List<SeekableSource.Located> summaryRecords = new ArrayList<>();
    private long records;
    private long messages;
    private long firstTime;
    private long lastTime;
    private ChunkSeen lastChunk;
    /** After a chunk that cannot be read, unknown channels and schemas are its consequence, not new problems. */
    private boolean unreadableChunk;
    private long dataEndOffset = -1;
    private long summaryStart = -1;

    private McapDoctor(SeekableSource source) {
        this.source = source;
    }

    /** Checks the file on {@code channel} (read from the start; not closed) with the default limits. */
    public static DoctorReport check(SeekableByteChannel channel) throws IOException {
        return check(channel, ReadOptions.defaults());
    }

    /** Checks the file on {@code channel}; chunks and records beyond the limits of {@code options} are problems. */
    public static DoctorReport check(SeekableByteChannel channel, ReadOptions options) throws IOException {
        McapDoctor doctor = new McapDoctor(new SeekableSource(channel, options));
        doctor.run();
        return new DoctorReport(doctor.problems, doctor.records, doctor.chunks.size(), doctor.messages);
    }

    private void problem(long offset, String type, String text) {
        problems.add("offset " + offset + ": " + type + ": " + text);
    }

    private void problem(McapFormatException e) {
        problems.add(e.getMessage());
    }

    private void run() throws IOException {
        long size = source.size();
        if (size < 8 || !Arrays.equals(source.read(0, 8, "file", "opening magic"), McapWriter.MAGIC)) {
            problem(0, "file", "missing or bad opening magic");
            return;
        }
        dataCrc.update(McapWriter.MAGIC);
        Footer footer = null;
        long footerOffset = -1;
        long position = 8;
        while (position < size) {
            SeekableSource.Located located = readAt(position);
            if (located == null) {
                break;
            }
            records++;
            if (records == 1 && located.opcode() != Opcode.HEADER) {
                problem(position, Opcode.name(located.opcode()), "the first record must be a Header");
            }
            if (located.opcode() == Opcode.FOOTER) {
                footer = (Footer) located.record();
                footerOffset = position;
                position += located.length();
                break;
            }
            visit(located);
            position += located.length();
        }
        if (footer == null) {
            problem(size, "file", "the file ends without a Footer record");
        } else {
            checkClosingMagic(position, size);
        }
        if (dataEndOffset < 0) {
            problem(footerOffset < 0 ? size : footerOffset, "file", "no DataEnd record");
        }
        crossCheck(footer, footerOffset);
    }

    /** Reads and decodes the record at {@code position}; framing errors end the scan (returns null). */
    private SeekableSource.Located readAt(long position) throws IOException {
        long size = source.size();
        if (size - position < RecordCodec.RECORD_PREFIX) {
            problem(position, "file", "truncated record: " + (size - position) + " bytes left, a record needs at least 9");
            return null;
        }
        byte[] prefix = source.read(position, RecordCodec.RECORD_PREFIX, "record", "record prefix");
        int opcode = prefix[0] & 0xFF;
        long length = McapStreamReader.littleEndian(prefix, 1);
        if (length < 0 || length > size - position - RecordCodec.RECORD_PREFIX) {
            problem(position, Opcode.name(opcode), "record length " + Long.toUnsignedString(length)
                    + " runs past the end of the file (" + (size - position - RecordCodec.RECORD_PREFIX) + " bytes left)");
            return null;
        }
        try {
            source.checkRecordLength(position, opcode, length);
        } catch (McapFormatException e) {
            problem(e);
            problem(position, Opcode.name(opcode), "not read: the check stops here");
            return null;
        }
        byte[] body = source.read(position + RecordCodec.RECORD_PREFIX, length, Opcode.name(opcode), "record body");
        if (dataEndOffset < 0 && opcode != Opcode.DATA_END) {
            dataCrc.update(prefix);
            dataCrc.update(body);
        }
        McapRecord record = null;
        if (Opcode.isKnown(opcode)) {
            try {
                record = RecordCodec.decode(opcode, new ByteSource(body, 0, body.length, position, Opcode.name(opcode)), true);
            } catch (McapFormatException e) {
                problem(e);
            }
        } else {
            problem(position, Opcode.name(opcode), "unknown opcode (skipped by readers)");
        }
        return new SeekableSource.Located(position, RecordCodec.RECORD_PREFIX + length, opcode, record);
    }

    private void checkClosingMagic(long position, long size) throws IOException {
        if (size - position < 8) {
            problem(position, "file", "the file ends " + (size - position) + " bytes after the Footer; expected the 8-byte closing magic");
        } else if (!Arrays.equals(source.read(position, 8, "file", "closing magic"), McapWriter.MAGIC)) {
            problem(position, "file", "bad closing magic");
        } else if (size - position > 8) {
            problem(position + 8, "file", (size - position - 8) + " bytes after the closing magic");
        }
    }

    /** Checks one record in file order and remembers what the cross-checks need. */
    private void visit(SeekableSource.Located located) throws IOException {
        McapRecord record = located.record();
        long offset = located.offset();
        // MessageIndex records belong to the chunk right before them; any other record ends that run.
        if (located.opcode() != Opcode.MESSAGE_INDEX && located.opcode() != Opcode.CHUNK) {
            leaveChunk();
        }
        if (dataEndOffset >= 0) {
            summaryRecords.add(located);
            if (record instanceof Message || record instanceof Chunk || record instanceof MessageIndex
                    || record instanceof Attachment || record instanceof Metadata || record instanceof Header
                    || record instanceof DataEnd) {
                problem(offset, Opcode.name(located.opcode()), "not allowed in the summary section");
            }
            return;
        }
        if (record == null) {
            return;
        }
        if (record instanceof Header) {
            if (records > 1) {
                problem(offset, "Header", "a second Header record");
            }
        } else if (record instanceof Schema s) {
            learnSchema(offset, s);
        } else if (record instanceof Channel c) {
            learnChannel(offset, c);
        } else if (record instanceof Message m) {
            countMessage(offset, m, null);
        } else if (record instanceof Chunk c) {
            visitChunk(located, c);
        } else if (record instanceof MessageIndex m) {
            visitMessageIndex(located, m);
        } else if (record instanceof Attachment a) {
            attachments.put(offset, new AttachmentSeen(located.length(), a.logTime(), a.createTime(), a.data().length,
                    a.name(), a.mediaType()));
        } else if (record instanceof Metadata) {
            metadata.put(offset, located);
        } else if (record instanceof DataEnd d) {
            dataEndOffset = offset;
            summaryStart = offset + located.length();
            if (d.dataSectionCrc() != 0 && d.dataSectionCrc() != dataCrc.getValue()) {
                problem(offset, "DataEnd", "CRC mismatch: data_section_crc " + d.dataSectionCrc() + ", computed "
                        + dataCrc.getValue());
            }
        } else {
            problem(offset, Opcode.name(located.opcode()), "summary record before DataEnd");
        }
    }

    private void learnSchema(long offset, Schema s) {
        if (s.id() == 0) {
            problem(offset, "Schema", "schema id 0 is reserved for \"no schema\"");
        }
        Schema previous = schemas.putIfAbsent(s.id(), s);
        if (previous != null && !previous.equals(s)) {
            problem(offset, "Schema", "schema id " + s.id() + " redefined with different content");
        }
    }

    private void learnChannel(long offset, Channel c) {
        if (c.schemaId() != 0 && !schemas.containsKey(c.schemaId()) && !unreadableChunk) {
            problem(offset, "Channel", "channel " + c.id() + " (" + c.topic() + ") uses schema " + c.schemaId()
                    + ", which no earlier record defines");
        }
        Channel previous = channels.putIfAbsent(c.id(), c);
        if (previous != null && !previous.equals(c)) {
            problem(offset, "Channel", "channel id " + c.id() + " redefined with different content");
        }
    }

    private void countMessage(long offset, Message m, Chunk chunk) {
        if (!channels.containsKey(m.channelId()) && !unreadableChunk) {
            problem(offset, "Message", "message on channel " + m.channelId() + ", which no earlier record defines");
        }
        if (chunk != null && (Long.compareUnsigned(m.logTime(), chunk.messageStartTime()) < 0
                || Long.compareUnsigned(m.logTime(), chunk.messageEndTime()) > 0)) {
            problem(offset, "Chunk", "message log time " + Long.toUnsignedString(m.logTime()) + " outside the chunk's range "
                    + Long.toUnsignedString(chunk.messageStartTime()) + ".." + Long.toUnsignedString(chunk.messageEndTime()));
        }
        if (messages == 0 || Long.compareUnsigned(m.logTime(), firstTime) < 0) {
            firstTime = m.logTime();
        }
        if (messages == 0 || Long.compareUnsigned(m.logTime(), lastTime) > 0) {
            lastTime = m.logTime();
        }
        messages++;
        messageCounts.merge(m.channelId(), 1L, Long::sum);
    }

    /** No MessageIndex can belong to the last chunk any more: its messages are let go. */
    private void leaveChunk() {
        if (lastChunk != null) {
            lastChunk.messages = null;
            lastChunk = null;
        }
    }

    private void visitChunk(SeekableSource.Located located, Chunk chunk) {
        leaveChunk();
        ChunkSeen seen = new ChunkSeen(located, chunk);
        chunks.put(located.offset(), seen);
        lastChunk = seen;
        try {
            byte[] records = ChunkCodec.decompress(chunk, located.offset(), true, source.maxChunkBytes());
            long first = 0;
            long last = 0;
            int count = 0;
            for (ChunkContents.Entry entry : ChunkContents.parse(records, located.offset(), true)) {
                if (entry.record() instanceof Schema s) {
                    learnSchema(located.offset(), s);
                } else if (entry.record() instanceof Channel c) {
                    learnChannel(located.offset(), c);
                } else if (entry.record() instanceof Message m) {
                    countMessage(located.offset(), m, chunk);
                    seen.messages.put(entry.offsetInChunk(), m);
                    first = count == 0 || Long.compareUnsigned(m.logTime(), first) < 0 ? m.logTime() : first;
                    last = count == 0 || Long.compareUnsigned(m.logTime(), last) > 0 ? m.logTime() : last;
                    count++;
                }
            }
            if (count > 0 && (first != chunk.messageStartTime() || last != chunk.messageEndTime())) {
                problem(located.offset(), "Chunk", "time range " + Long.toUnsignedString(chunk.messageStartTime()) + ".."
                        + Long.toUnsignedString(chunk.messageEndTime()) + " but its messages span "
                        + Long.toUnsignedString(first) + ".." + Long.toUnsignedString(last));
            }
        } catch (McapFormatException e) {
            seen.damaged = true;
            unreadableChunk = true;
            problem(e);
        }
    }

    private void visitMessageIndex(SeekableSource.Located located, MessageIndex index) {
        if (lastChunk == null) {
            problem(located.offset(), "MessageIndex", "not preceded by a Chunk and its other MessageIndex records");
            return;
        }
        lastChunk.indexes.put(index.channelId(), located.offset());
        lastChunk.indexLength += located.length();
        if (lastChunk.damaged) {
            return;
        }
        long expected = lastChunk.messages.values().stream().filter(m -> m.channelId() == index.channelId()).count();
        if (expected != index.size()) {
            problem(located.offset(), "MessageIndex", "channel " + index.channelId() + " has " + index.size()
                    + " entries but the chunk at " + lastChunk.offset + " has " + expected + " of its messages");
        }
        for (int i = 0; i < index.size(); i++) {
            Message m = lastChunk.messages.get(index.offsets()[i]);
            if (m == null || m.channelId() != index.channelId() || m.logTime() != index.logTimes()[i]) {
                problem(located.offset(), "MessageIndex", "entry " + i + " (log time "
                        + Long.toUnsignedString(index.logTimes()[i]) + ", chunk offset " + Long.toUnsignedString(index.offsets()[i])
                        + ") does not point at a message of channel " + index.channelId() + " with that log time");
                return;
            }
        }
    }

    /** Summary section, indexes, statistics, summary offsets and Footer against what the scan found. */
    private void crossCheck(Footer footer, long footerOffset) throws IOException {
        if (footer == null) {
            return;
        }
        boolean hasSummary = !summaryRecords.isEmpty();
        long expectedStart = hasSummary ? summaryStart : 0;
        if (footer.summaryStart() != expectedStart) {
            problem(footerOffset, "Footer", "summary_start " + Long.toUnsignedString(footer.summaryStart())
                    + ", expected " + expectedStart);
        }
        checkSummaryCrc(footer, footerOffset);
        SummaryBuilder summary = new SummaryBuilder();
        List<SeekableSource.Located> offsets = new ArrayList<>();
        for (SeekableSource.Located located : summaryRecords) {
            McapRecord record = located.record();
            if (record instanceof SummaryOffset) {
                offsets.add(located); // checked with their offsets in the file
            } else if (record instanceof Schema s) {
                checkRepeated(located.offset(), "schema", s.id(), s, schemas.get(s.id()));
            } else if (record instanceof Channel c) {
                checkRepeated(located.offset(), "channel", c.id(), c, channels.get(c.id()));
            } else {
                summary.addIndexRecord(record);
            }
        }
        if (summary.statistics != null) {
            checkStatistics(summary.statistics);
        }
        checkChunkIndexes(summary.chunkIndexes);
        checkAttachmentIndexes(summary.attachmentIndexes);
        checkMetadataIndexes(summary.metadataIndexes);
        checkSummaryOffsets(offsets, footer, footerOffset);
    }

    private void checkRepeated(long offset, String kind, int id, McapRecord summary, McapRecord data) {
        if (data == null && !unreadableChunk) {
            problem(offset, Opcode.name(summary.opcode()), "summary " + kind + " " + id + " is not in the data section");
        } else if (data != null && !data.equals(summary)) {
            problem(offset, Opcode.name(summary.opcode()), "summary " + kind + " " + id + " differs from the data section's");
        }
    }

    private void checkSummaryCrc(Footer footer, long footerOffset) throws IOException {
        if (footer.summaryCrc() == 0 || summaryStart < 0) {
            return;
        }
        CRC32 crc = new CRC32();
        crc.update(source.read(summaryStart, footerOffset - summaryStart, "Footer", "summary section"));
        crc.update(source.read(footerOffset, RecordCodec.RECORD_PREFIX + 16, "Footer", "Footer fields"));
        if (crc.getValue() != footer.summaryCrc()) {
            problem(footerOffset, "Footer", "CRC mismatch: summary_crc " + footer.summaryCrc() + ", computed " + crc.getValue());
        }
    }

    private void checkStatistics(Statistics s) {
        expect("message_count", s.messageCount(), messages);
        expect("schema_count", s.schemaCount(), schemas.size());
        expect("channel_count", s.channelCount(), channels.size());
        expect("attachment_count", s.attachmentCount(), attachments.size());
        expect("metadata_count", s.metadataCount(), metadata.size());
        expect("chunk_count", s.chunkCount(), chunks.size());
        expect("message_start_time", s.messageStartTime(), messages == 0 ? 0 : firstTime);
        expect("message_end_time", s.messageEndTime(), messages == 0 ? 0 : lastTime);
        if (!new TreeMap<>(s.channelMessageCounts()).equals(messageCounts)) {
            problems.add("Statistics: channel_message_counts " + new TreeMap<>(s.channelMessageCounts())
                    + ", counted " + messageCounts);
        }
    }

    private void expect(String field, long stated, long counted) {
        if (stated != counted) {
            problems.add("Statistics: " + field + " " + Long.toUnsignedString(stated) + ", counted "
                    + Long.toUnsignedString(counted));
        }
    }

    private void checkChunkIndexes(List<ChunkIndex> indexes) {
        if (!indexes.isEmpty() && indexes.size() != chunks.size()) {
            problems.add("ChunkIndex: " + indexes.size() + " chunk indexes for " + chunks.size() + " chunks");
        }
        for (ChunkIndex index : indexes) {
            ChunkSeen seen = chunks.get(index.chunkStartOffset());
            String where = "ChunkIndex for offset " + index.chunkStartOffset() + ": ";
            if (seen == null) {
                problems.add(where + "no Chunk record starts there");
                continue;
            }
            List<String> wrong = new ArrayList<>();
            compare(wrong, "chunk_length", index.chunkLength(), seen.length);
            compare(wrong, "message_start_time", index.messageStartTime(), seen.messageStartTime);
            compare(wrong, "message_end_time", index.messageEndTime(), seen.messageEndTime);
            compare(wrong, "compressed_size", index.compressedSize(), seen.compressedSize);
            compare(wrong, "uncompressed_size", index.uncompressedSize(), seen.uncompressedSize);
            if (!index.compression().equals(seen.compression)) {
                wrong.add("compression \"" + index.compression() + "\" but the chunk says \"" + seen.compression + "\"");
            }
            if (!index.messageIndexOffsets().isEmpty()) {
                compare(wrong, "message_index_length", index.messageIndexLength(), seen.indexLength);
                if (!new TreeMap<>(index.messageIndexOffsets()).equals(new TreeMap<>(seen.indexes))) {
                    wrong.add("message_index_offsets " + new TreeMap<>(index.messageIndexOffsets())
                            + " but the MessageIndex records after the chunk are at " + new TreeMap<>(seen.indexes));
                }
            }
            for (String w : wrong) {
                problems.add(where + w);
            }
        }
    }

    private static void compare(List<String> wrong, String field, long stated, long actual) {
        if (stated != actual) {
            wrong.add(field + " " + Long.toUnsignedString(stated) + " but the record has " + Long.toUnsignedString(actual));
        }
    }

    private void checkAttachmentIndexes(List<AttachmentIndex> indexes) {
        if (!indexes.isEmpty() && indexes.size() != attachments.size()) {
            problems.add("AttachmentIndex: " + indexes.size() + " attachment indexes for " + attachments.size() + " attachments");
        }
        for (AttachmentIndex index : indexes) {
            AttachmentSeen a = attachments.get(index.offset());
            String where = "AttachmentIndex for offset " + index.offset() + ": ";
            if (a == null) {
                problems.add(where + "no intact Attachment record starts there");
                continue;
            }
            List<String> wrong = new ArrayList<>();
            compare(wrong, "length", index.length(), a.length());
            compare(wrong, "log_time", index.logTime(), a.logTime());
            compare(wrong, "create_time", index.createTime(), a.createTime());
            compare(wrong, "data_size", index.dataSize(), a.dataSize());
            if (!index.name().equals(a.name()) || !index.mediaType().equals(a.mediaType())) {
                wrong.add("name/media_type \"" + index.name() + "\"/\"" + index.mediaType() + "\" but the attachment has \""
                        + a.name() + "\"/\"" + a.mediaType() + "\"");
            }
            for (String w : wrong) {
                problems.add(where + w);
            }
        }
    }

    private void checkMetadataIndexes(List<MetadataIndex> indexes) {
        if (!indexes.isEmpty() && indexes.size() != metadata.size()) {
            problems.add("MetadataIndex: " + indexes.size() + " metadata indexes for " + metadata.size() + " metadata records");
        }
        for (MetadataIndex index : indexes) {
            SeekableSource.Located located = metadata.get(index.offset());
            String where = "MetadataIndex for offset " + index.offset() + ": ";
            if (located == null || !(located.record() instanceof Metadata m)) {
                problems.add(where + "no intact Metadata record starts there");
            } else if (located.length() != index.length() || !m.name().equals(index.name())) {
                problems.add(where + "length " + index.length() + " name \"" + index.name() + "\" but the record has length "
                        + located.length() + " name \"" + m.name() + "\"");
            }
        }
    }

    private void checkSummaryOffsets(List<SeekableSource.Located> offsets, Footer footer, long footerOffset) {
        long expectedStart = offsets.isEmpty() ? 0 : offsets.get(0).offset();
        if (footer.summaryOffsetStart() != expectedStart) {
            problem(footerOffset, "Footer", "summary_offset_start " + Long.toUnsignedString(footer.summaryOffsetStart())
                    + ", expected " + expectedStart);
        }
        for (SeekableSource.Located located : offsets) {
            SummaryOffset offset = (SummaryOffset) located.record();
            long start = offset.groupStart();
            long end = start + offset.groupLength();
            long covered = 0;
            boolean startsAtRecord = false;
            for (SeekableSource.Located record : summaryRecords) {
                if (record.offset() == start) {
                    startsAtRecord = true;
                }
                if (record.offset() >= start && record.offset() < end) {
                    if (record.opcode() != offset.groupOpcode()) {
                        problem(located.offset(), "SummaryOffset", "group of " + Opcode.name(offset.groupOpcode())
                                + " contains a " + Opcode.name(record.opcode()) + " at offset " + record.offset());
                        return;
                    }
                    covered += record.length();
                }
            }
            if (!startsAtRecord || covered != offset.groupLength()) {
                problem(located.offset(), "SummaryOffset", "group " + Opcode.name(offset.groupOpcode()) + " at "
                        + start + " of length " + offset.groupLength() + " does not cover whole records ("
                        + covered + " bytes of records found)");
            }
        }
    }

    /** A chunk as the scan met it: its record, its messages by offset, and the MessageIndex records after it. */
    /**
     * What the cross-checks need of a chunk: its place and stated fields, and its MessageIndex
     * records. Its messages are kept only while its MessageIndex records may still follow (until
     * any other record), so the doctor holds one chunk's messages at a time, not the file's.
     */
    private static final class ChunkSeen {
        final long offset;
        final long length;
        final long messageStartTime;
        final long messageEndTime;
        final long compressedSize;
        final long uncompressedSize;
        final String compression;
        Map<Long, Message> messages = new TreeMap<>();
        final Map<Integer, Long> indexes = new TreeMap<>();
        long indexLength;
        boolean damaged;

        ChunkSeen(SeekableSource.Located located, Chunk chunk) {
            this.offset = located.offset();
            this.length = located.length();
            this.messageStartTime = chunk.messageStartTime();
            this.messageEndTime = chunk.messageEndTime();
            this.compressedSize = chunk.records().length;
            this.uncompressedSize = chunk.uncompressedSize();
            this.compression = chunk.compression();
        }
    }

    /** What the cross-checks need of an attachment (not its data, which may be large). */
    private record AttachmentSeen(long length, long logTime, long createTime, long dataSize, String name,
            String mediaType) {
    }
}
