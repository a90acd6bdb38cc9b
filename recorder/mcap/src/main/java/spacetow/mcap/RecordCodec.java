package spacetow.mcap;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.TreeMap;
import java.util.zip.CRC32;

/**
 * Serialises records to bytes and back, field by field as the MCAP specification lays them out.
 * Encoding sorts every map by key, so the same record always gives the same bytes. Decoding reads
 * the known fields and ignores any bytes left at the end of a record (later format versions may
 * append fields).
 */
final class RecordCodec {
    /** Opcode byte plus uint64 length. */
    static final int RECORD_PREFIX = 9;
    /** The filler some writers append to records; used only to produce the conformance "pad" variants. */
    private static final byte[] PADDING = {0x01, (byte) 0xFF, (byte) 0xFF};
    /** A Message record's fields before its payload: channel id, sequence, log and publish time. */
    private static final int MESSAGE_FIXED_FIELDS = 2 + 4 + 8 + 8;

    private RecordCodec() {
    }

    /**
     * Appends one whole record (opcode, length, body) to {@code sink}.
     *
     * @param pad append filler bytes after the fields, for record types that may carry them
     * @param attachmentCrc compute the CRC of an Attachment record (otherwise 0 is written)
     * @return the record's length in bytes including opcode and length prefix
     */
    static int write(ByteSink sink, McapRecord record, boolean pad, boolean attachmentCrc) {
        int start = sink.size();
        sink.u8(record.opcode());
        sink.u64(0);
        writeBody(sink, record, attachmentCrc);
        if (pad && mayBePadded(record.opcode())) {
            sink.bytes(PADDING);
        }
        sink.putU64(start + 1, sink.size() - start - RECORD_PREFIX);
        return sink.size() - start;
    }

    /**
     * Appends a Message record from its fields, as {@link #write} appends a {@link Message} of
     * them, without building one: the payload is {@code length} bytes of {@code data} from
     * {@code offset}. Returns the record's length including opcode and length prefix.
     */
    static int writeMessage(ByteSink sink, int channelId, long sequence, long logTime, long publishTime, byte[] data,
            int offset, int length) {
        int start = sink.size();
        sink.u8(Opcode.MESSAGE);
        sink.u64(MESSAGE_FIXED_FIELDS + length);
        sink.u16(channelId);
        sink.u32(sequence);
        sink.u64(logTime);
        sink.u64(publishTime);
        sink.bytes(data, offset, length);
        return sink.size() - start;
    }

    /** Message, Chunk, DataEnd and Footer have no room for trailing bytes (their last field runs to the end or their length is fixed). */
    private static boolean mayBePadded(int opcode) {
        return opcode != Opcode.MESSAGE && opcode != Opcode.CHUNK && opcode != Opcode.DATA_END && opcode != Opcode.FOOTER;
    }

    private static void writeBody(ByteSink sink, McapRecord record, boolean attachmentCrc) {
        if (record instanceof Header h) {
            sink.string(h.profile());
            sink.string(h.library());
        } else if (record instanceof Footer f) {
            sink.u64(f.summaryStart());
            sink.u64(f.summaryOffsetStart());
            sink.u32(f.summaryCrc());
        } else if (record instanceof Schema s) {
            sink.u16(s.id());
            sink.string(s.name());
            sink.string(s.encoding());
            sink.u32(s.data().length);
            sink.bytes(s.data());
        } else if (record instanceof Channel c) {
            sink.u16(c.id());
            sink.u16(c.schemaId());
            sink.string(c.topic());
            sink.string(c.messageEncoding());
            writeStringMap(sink, c.metadata());
        } else if (record instanceof Message m) {
            sink.u16(m.channelId());
            sink.u32(m.sequence());
            sink.u64(m.logTime());
            sink.u64(m.publishTime());
            sink.bytes(m.data());
        } else if (record instanceof Chunk c) {
            sink.u64(c.messageStartTime());
            sink.u64(c.messageEndTime());
            sink.u64(c.uncompressedSize());
            sink.u32(c.uncompressedCrc());
            sink.string(c.compression());
            sink.u64(c.records().length);
            sink.bytes(c.records());
        } else if (record instanceof MessageIndex m) {
            sink.u16(m.channelId());
            sink.u32(16L * m.size());
            for (int i = 0; i < m.size(); i++) {
                sink.u64(m.logTimes()[i]);
                sink.u64(m.offsets()[i]);
            }
        } else if (record instanceof ChunkIndex c) {
            sink.u64(c.messageStartTime());
            sink.u64(c.messageEndTime());
            sink.u64(c.chunkStartOffset());
            sink.u64(c.chunkLength());
            Map<Integer, Long> offsets = new TreeMap<>(c.messageIndexOffsets());
            sink.u32(10L * offsets.size());
            offsets.forEach((channel, offset) -> {
                sink.u16(channel);
                sink.u64(offset);
            });
            sink.u64(c.messageIndexLength());
            sink.string(c.compression());
            sink.u64(c.compressedSize());
            sink.u64(c.uncompressedSize());
        } else if (record instanceof Attachment a) {
            int crcStart = sink.size();
            sink.u64(a.logTime());
            sink.u64(a.createTime());
            sink.string(a.name());
            sink.string(a.mediaType());
            sink.u64(a.data().length);
            sink.bytes(a.data());
            long crc = 0;
            if (attachmentCrc) {
                CRC32 crc32 = new CRC32();
                crc32.update(sink.array(), crcStart, sink.size() - crcStart);
                crc = crc32.getValue();
            }
            sink.u32(crc);
        } else if (record instanceof AttachmentIndex a) {
            sink.u64(a.offset());
            sink.u64(a.length());
            sink.u64(a.logTime());
            sink.u64(a.createTime());
            sink.u64(a.dataSize());
            sink.string(a.name());
            sink.string(a.mediaType());
        } else if (record instanceof Statistics s) {
            sink.u64(s.messageCount());
            sink.u16(s.schemaCount());
            sink.u32(s.channelCount());
            sink.u32(s.attachmentCount());
            sink.u32(s.metadataCount());
            sink.u32(s.chunkCount());
            sink.u64(s.messageStartTime());
            sink.u64(s.messageEndTime());
            Map<Integer, Long> counts = new TreeMap<>(s.channelMessageCounts());
            sink.u32(10L * counts.size());
            counts.forEach((channel, count) -> {
                sink.u16(channel);
                sink.u64(count);
            });
        } else if (record instanceof Metadata m) {
            sink.string(m.name());
            writeStringMap(sink, m.metadata());
        } else if (record instanceof MetadataIndex m) {
            sink.u64(m.offset());
            sink.u64(m.length());
            sink.string(m.name());
        } else if (record instanceof SummaryOffset s) {
            sink.u8(s.groupOpcode());
            sink.u64(s.groupStart());
            sink.u64(s.groupLength());
        } else if (record instanceof DataEnd d) {
            sink.u32(d.dataSectionCrc());
        }
    }

    /** A uint32 byte length, then key/value string pairs in key order. */
    private static void writeStringMap(ByteSink sink, Map<String, String> map) {
        int lengthAt = sink.size();
        sink.u32(0);
        new TreeMap<>(map).forEach((key, value) -> {
            sink.string(key);
            sink.string(value);
        });
        sink.putU32(lengthAt, sink.size() - lengthAt - 4);
    }

    /**
     * Decodes one record body. Returns {@code null} for opcodes the specification does not define
     * (readers skip those). Attachment CRCs are checked when {@code validateCrcs} and the stored
     * CRC is not 0.
     */
    static McapRecord decode(int opcode, ByteSource in, boolean validateCrcs) throws McapFormatException {
        return switch (opcode) {
            case Opcode.HEADER -> new Header(in.string("profile"), in.string("library"));
            case Opcode.FOOTER -> new Footer(in.u64("summary_start"), in.u64("summary_offset_start"),
                    in.u32("summary_crc"));
            case Opcode.SCHEMA -> new Schema(in.u16("id"), in.string("name"), in.string("encoding"),
                    in.bytes(in.u32("data length"), "data"));
            case Opcode.CHANNEL -> new Channel(in.u16("id"), in.u16("schema_id"), in.string("topic"),
                    in.string("message_encoding"), readStringMap(in, "metadata"));
            case Opcode.MESSAGE -> new Message(in.u16("channel_id"), in.u32("sequence"), in.u64("log_time"),
                    in.u64("publish_time"), in.bytes(in.remaining(), "data"));
            case Opcode.CHUNK -> new Chunk(in.u64("message_start_time"), in.u64("message_end_time"),
                    in.u64("uncompressed_size"), in.u32("uncompressed_crc"), in.string("compression"),
                    in.bytes(in.u64("records length"), "records"));
            case Opcode.MESSAGE_INDEX -> readMessageIndex(in);
            case Opcode.CHUNK_INDEX -> new ChunkIndex(in.u64("message_start_time"), in.u64("message_end_time"),
                    in.u64("chunk_start_offset"), in.u64("chunk_length"), readU16U64Map(in, "message_index_offsets"),
                    in.u64("message_index_length"), in.string("compression"), in.u64("compressed_size"),
                    in.u64("uncompressed_size"));
            case Opcode.ATTACHMENT -> readAttachment(in, validateCrcs);
            case Opcode.ATTACHMENT_INDEX -> new AttachmentIndex(in.u64("offset"), in.u64("length"),
                    in.u64("log_time"), in.u64("create_time"), in.u64("data_size"), in.string("name"),
                    in.string("media_type"));
            case Opcode.STATISTICS -> new Statistics(in.u64("message_count"), in.u16("schema_count"),
                    in.u32("channel_count"), in.u32("attachment_count"), in.u32("metadata_count"),
                    in.u32("chunk_count"), in.u64("message_start_time"), in.u64("message_end_time"),
                    readU16U64Map(in, "channel_message_counts"));
            case Opcode.METADATA -> new Metadata(in.string("name"), readStringMap(in, "metadata"));
            case Opcode.METADATA_INDEX -> new MetadataIndex(in.u64("offset"), in.u64("length"), in.string("name"));
            case Opcode.SUMMARY_OFFSET -> new SummaryOffset(in.u8("group_opcode"), in.u64("group_start"),
                    in.u64("group_length"));
            case Opcode.DATA_END -> new DataEnd(in.u32("data_section_crc"));
            default -> null;
        };
    }

    private static MessageIndex readMessageIndex(ByteSource in) throws McapFormatException {
        int channelId = in.u16("channel_id");
        ByteSource entries = in.slice(in.u32("records length"), "records");
        if (entries.remaining() % 16 != 0) {
            throw in.error("misaligned field records", "a multiple of 16 bytes", entries.remaining() + " bytes");
        }
        int count = entries.remaining() / 16;
        long[] logTimes = new long[count];
        long[] offsets = new long[count];
        for (int i = 0; i < count; i++) {
            logTimes[i] = entries.u64("log_time");
            offsets[i] = entries.u64("offset");
        }
        return new MessageIndex(channelId, logTimes, offsets);
    }

    private static Attachment readAttachment(ByteSource in, boolean validateCrcs) throws McapFormatException {
        int crcStart = in.position();
        long logTime = in.u64("log_time");
        long createTime = in.u64("create_time");
        String name = in.string("name");
        String mediaType = in.string("media_type");
        byte[] data = in.bytes(in.u64("data length"), "data");
        int crcEnd = in.position();
        long crc = in.u32("crc");
        if (validateCrcs && crc != 0) {
            CRC32 crc32 = new CRC32();
            crc32.update(in.buffer(), crcStart, crcEnd - crcStart);
            if (crc32.getValue() != crc) {
                throw in.error("CRC mismatch", "crc " + crc, "crc " + crc32.getValue() + " of the attachment fields");
            }
        }
        return new Attachment(logTime, createTime, name, mediaType, data, crc);
    }

    private static Map<String, String> readStringMap(ByteSource in, String field) throws McapFormatException {
        ByteSource entries = in.slice(in.u32(field), field);
        Map<String, String> map = new LinkedHashMap<>();
        while (entries.remaining() > 0) {
            map.put(entries.string(field), entries.string(field));
        }
        return map;
    }

    private static Map<Integer, Long> readU16U64Map(ByteSource in, String field) throws McapFormatException {
        ByteSource entries = in.slice(in.u32(field), field);
        if (entries.remaining() % 10 != 0) {
            throw in.error("misaligned field " + field, "a multiple of 10 bytes", entries.remaining() + " bytes");
        }
        Map<Integer, Long> map = new LinkedHashMap<>();
        while (entries.remaining() > 0) {
            map.put(entries.u16(field), entries.u64(field));
        }
        return map;
    }
}
