package spacetow.mcap;

import java.util.ArrayList;
import java.util.List;

/** Splits a chunk's uncompressed records into records, each with its offset inside the chunk. */
final class ChunkContents {
    /** One record from a chunk and where it starts in the uncompressed records. */
    record Entry(long offsetInChunk, McapRecord record) {
    }

    private ChunkContents() {
    }

    /**
     * The leading whole records of a chunk's records that were cut short: parsing stops at the
     * first record that is incomplete or does not decode.
     */
    static List<Entry> parsePrefix(byte[] records) {
        List<Entry> out = new ArrayList<>();
        int position = 0;
        while (records.length - position >= RecordCodec.RECORD_PREFIX) {
            int opcode = records[position] & 0xFF;
            int bodyStart = position + RecordCodec.RECORD_PREFIX;
            int bodyEnd = bodyEnd(records, position);
            if (bodyEnd < 0) {
                break;
            }
            if (opcode == Opcode.SCHEMA || opcode == Opcode.CHANNEL || opcode == Opcode.MESSAGE) {
                try {
                    out.add(new Entry(position, RecordCodec.decode(opcode,
                            new ByteSource(records, bodyStart, bodyEnd, -1, "Chunk", position), true)));
                } catch (McapFormatException e) {
                    break;
                }
            } else if (Opcode.isKnown(opcode)) {
                break;
            }
            position = bodyEnd;
        }
        return out;
    }

    /**
     * The Schema and Channel records of a chunk's records, decoding nothing else: what a reader
     * that finds its messages through the message indexes still checks against what it knows.
     */
    static List<McapRecord> definitions(byte[] records, long chunkOffset) throws McapFormatException {
        List<McapRecord> out = new ArrayList<>();
        int position = 0;
        while (records.length - position >= RecordCodec.RECORD_PREFIX) {
            int opcode = records[position] & 0xFF;
            int bodyEnd = bodyEnd(records, position);
            if (bodyEnd < 0) {
                throw new McapFormatException("truncated " + Opcode.name(opcode) + " record at chunk offset " + position,
                        chunkOffset, "Chunk", Long.toUnsignedString(McapStreamReader.littleEndian(records, position + 1))
                                + " bytes", (records.length - position - RecordCodec.RECORD_PREFIX) + " bytes left in the chunk");
            }
            if (opcode == Opcode.SCHEMA || opcode == Opcode.CHANNEL) {
                out.add(RecordCodec.decode(opcode, new ByteSource(records, position + RecordCodec.RECORD_PREFIX, bodyEnd,
                        chunkOffset, "Chunk", position), true));
            }
            position = bodyEnd;
        }
        return out;
    }

    /** Where the record starting at {@code position} ends, or -1 when its length runs past the records. */
    private static int bodyEnd(byte[] records, int position) {
        long length = McapStreamReader.littleEndian(records, position + 1);
        int bodyStart = position + RecordCodec.RECORD_PREFIX;
        return length < 0 || length > records.length - bodyStart ? -1 : bodyStart + (int) length;
    }

    /**
     * Parses every record of {@code records}. Only Schema, Channel and Message may appear in a
     * chunk; records with opcodes the specification does not define are skipped.
     *
     * @param chunkOffset file offset of the Chunk record, for error messages
     */
    static List<Entry> parse(byte[] records, long chunkOffset, boolean validateCrcs) throws McapFormatException {
        List<Entry> out = new ArrayList<>();
        int position = 0;
        while (position < records.length) {
            if (records.length - position < RecordCodec.RECORD_PREFIX) {
                throw new McapFormatException("truncated record at chunk offset " + position, chunkOffset, "Chunk",
                        "a 9-byte opcode and length", (records.length - position) + " bytes left in the chunk");
            }
            ByteSource prefix = new ByteSource(records, position, records.length, chunkOffset, "Chunk");
            int opcode = prefix.u8("opcode");
            long length = prefix.u64("length");
            if (Long.compareUnsigned(length, prefix.remaining()) > 0) {
                throw new McapFormatException("truncated " + Opcode.name(opcode) + " record at chunk offset " + position,
                        chunkOffset, "Chunk", Long.toUnsignedString(length) + " bytes", prefix.remaining() + " bytes left in the chunk");
            }
            int bodyStart = prefix.position();
            int bodyEnd = bodyStart + (int) length;
            if (opcode == Opcode.SCHEMA || opcode == Opcode.CHANNEL || opcode == Opcode.MESSAGE) {
                ByteSource body = new ByteSource(records, bodyStart, bodyEnd, chunkOffset, "Chunk", position);
                out.add(new Entry(position, RecordCodec.decode(opcode, body, validateCrcs)));
            } else if (Opcode.isKnown(opcode)) {
                throw new McapFormatException("record not allowed in a chunk at chunk offset " + position, chunkOffset,
                        "Chunk", "Schema, Channel or Message", Opcode.name(opcode));
            }
            position = bodyEnd;
        }
        return out;
    }
}
