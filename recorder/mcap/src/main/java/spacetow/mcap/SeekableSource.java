package spacetow.mcap;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.SeekableByteChannel;

/**
 * Random access to a file of known size. Every read is checked against the size first, so no
 * length or offset field of the file can make it allocate more than the file holds. Small reads
 * are served from a 64 KiB window, so walking a file record by record (doctor, recovery) costs
 * one channel read per window rather than two per record.
 */
final class SeekableSource {
    private static final int WINDOW = 1 << 16;

    private final SeekableByteChannel channel;
    private final ReadOptions limits;
    private final long size;
    private final byte[] window;
    private long windowStart = -1;
    private int windowLength;

    SeekableSource(SeekableByteChannel channel, ReadOptions limits) throws IOException {
        this.channel = channel;
        this.limits = limits;
        this.size = channel.size();
        this.window = new byte[(int) Math.min(WINDOW, size)];
    }

    long size() {
        return size;
    }

    SeekableByteChannel channel() {
        return channel;
    }

    /** The largest chunk expansion accepted ({@link ReadOptions#maxChunkBytes()}). */
    long maxChunkBytes() {
        return limits.maxChunkBytes();
    }

    /**
     * Refuses a record body longer than {@link ReadOptions#maxRecordBytes()} before it is read,
     * so no length field can make a reader hold more than the limit, however large the file.
     */
    void checkRecordLength(long offset, int opcode, long length) throws McapFormatException {
        checkRecordLength(offset, opcode, length, limits);
    }

    static void checkRecordLength(long offset, int opcode, long length, ReadOptions limits) throws McapFormatException {
        if (Long.compareUnsigned(length, limits.maxRecordBytes()) > 0) {
            throw new McapFormatException("record too long", offset, Opcode.name(opcode),
                    "length <= " + limits.maxRecordBytes() + " bytes (" + ChunkCodec.CHUNK_LIMIT + " "
                            + limits.maxChunkBytes() + " and room for compression)",
                    Long.toUnsignedString(length));
        }
    }

    /** Exactly {@code length} bytes at {@code offset}; {@code what} names them for the error. */
    byte[] read(long offset, long length, String type, String what) throws IOException {
        if (offset < 0 || length < 0 || offset > size || length > size - offset || length > McapStreamReader.MAX_RECORD) {
            throw new McapFormatException("out of bounds: " + what, offset, type,
                    "a range inside the file of " + size + " bytes",
                    Long.toUnsignedString(length) + " bytes at offset " + Long.toUnsignedString(offset));
        }
        byte[] out = new byte[(int) length];
        if (length <= window.length / 4) {
            if (offset < windowStart || offset + length > windowStart + windowLength) {
                windowStart = offset;
                windowLength = (int) Math.min(window.length, size - offset);
                fill(window, windowLength, offset, type, what);
            }
            System.arraycopy(window, (int) (offset - windowStart), out, 0, (int) length);
        } else {
            fill(out, out.length, offset, type, what);
        }
        return out;
    }

    private void fill(byte[] target, int length, long offset, String type, String what) throws IOException {
        ByteBuffer buffer = ByteBuffer.wrap(target, 0, length);
        channel.position(offset);
        while (buffer.hasRemaining()) {
            if (channel.read(buffer) < 0) {
                windowStart = -1;
                throw new McapFormatException("file shrank while reading " + what, offset, type, length + " bytes",
                        buffer.position() + " bytes");
            }
        }
    }

    /**
     * The record at {@code offset}, which must have opcode {@code expectedOpcode} (or any known
     * opcode when it is -1). The record's whole length must lie inside the file.
     */
    Located readRecord(long offset, int expectedOpcode, String why) throws IOException {
        String expectedName = expectedOpcode < 0 ? "record" : Opcode.name(expectedOpcode);
        byte[] prefix = read(offset, RecordCodec.RECORD_PREFIX, expectedName, why);
        int opcode = prefix[0] & 0xFF;
        if (expectedOpcode >= 0 && opcode != expectedOpcode) {
            throw new McapFormatException("wrong record type (" + why + ")", offset, expectedName, expectedName,
                    Opcode.name(opcode));
        }
        long length = McapStreamReader.littleEndian(prefix, 1);
        String type = Opcode.name(opcode);
        checkRecordLength(offset, opcode, length);
        byte[] body = read(offset + RecordCodec.RECORD_PREFIX, length, type, type + " record body");
        McapRecord record = Opcode.isKnown(opcode)
                ? RecordCodec.decode(opcode, new ByteSource(body, 0, body.length, offset, type), true)
                : null;
        return new Located(offset, RecordCodec.RECORD_PREFIX + length, opcode, record);
    }

    /** A record and where it is: offset and total length (prefix included). */
    record Located(long offset, long length, int opcode, McapRecord record) {
    }
}
