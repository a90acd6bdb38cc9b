package spacetow.mcap;

import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;

/**
 * Reads little-endian fields from one record body, {@code buffer[start, end)}. Every read checks
 * the bytes left first, so a length field that points past the record raises
 * {@link McapFormatException} before anything is allocated.
 */
final class ByteSource {
    private final byte[] buffer;
    private final int end;
    private final long recordOffset;
    private final String recordType;
    /** Offset of the record inside its chunk's records, or -1 for a top-level record. */
    private final long offsetInChunk;
    private int position;

    /**
     * @param recordOffset file offset of the record, for error messages
     * @param recordType record type name, for error messages
     */
    ByteSource(byte[] buffer, int start, int end, long recordOffset, String recordType) {
        this(buffer, start, end, recordOffset, recordType, -1);
    }

    /** A source for a record inside a chunk: errors name the chunk's file offset and the record's offset inside it. */
    ByteSource(byte[] buffer, int start, int end, long recordOffset, String recordType, long offsetInChunk) {
        this.buffer = buffer;
        this.position = start;
        this.end = end;
        this.recordOffset = recordOffset;
        this.recordType = recordType;
        this.offsetInChunk = offsetInChunk;
    }

    private String where(String problem) {
        return offsetInChunk < 0 ? problem : problem + " (record at chunk offset " + offsetInChunk + ")";
    }

    int position() {
        return position;
    }

    int remaining() {
        return end - position;
    }

    byte[] buffer() {
        return buffer;
    }

    private void need(long count, String field) throws McapFormatException {
        if (count > remaining() || count < 0) {
            throw new McapFormatException(where("truncated field " + field), recordOffset, recordType,
                    Long.toUnsignedString(count) + " bytes", remaining() + " bytes left in the record");
        }
    }

    int u8(String field) throws McapFormatException {
        need(1, field);
        return buffer[position++] & 0xFF;
    }

    int u16(String field) throws McapFormatException {
        need(2, field);
        int value = (buffer[position] & 0xFF) | (buffer[position + 1] & 0xFF) << 8;
        position += 2;
        return value;
    }

    long u32(String field) throws McapFormatException {
        return littleEndian(4, field);
    }

    long u64(String field) throws McapFormatException {
        return littleEndian(8, field);
    }

    /** The next {@code size} bytes as an unsigned little-endian number (size 8 fills the long's sign bit). */
    private long littleEndian(int size, String field) throws McapFormatException {
        need(size, field);
        long value = 0;
        for (int i = size - 1; i >= 0; i--) {
            value = value << 8 | (buffer[position + i] & 0xFF);
        }
        position += size;
        return value;
    }

    /** {@code length} raw bytes, copied out. */
    byte[] bytes(long length, String field) throws McapFormatException {
        need(length, field);
        byte[] out = Arrays.copyOfRange(buffer, position, position + (int) length);
        position += (int) length;
        return out;
    }

    /** A sub-source over the next {@code length} bytes; this source skips past them. */
    ByteSource slice(long length, String field) throws McapFormatException {
        need(length, field);
        ByteSource slice = new ByteSource(buffer, position, position + (int) length, recordOffset, recordType,
                offsetInChunk);
        position += (int) length;
        return slice;
    }

    /** A uint32-prefixed UTF-8 string; malformed UTF-8 is a format error. */
    String string(String field) throws McapFormatException {
        if (remaining() < 4) {
            need(4, field + " length");
        }
        long length = u32(field);
        need(length, field);
        if (isAscii(position, (int) length)) {
            // Fast path for the common case; ASCII is valid UTF-8 byte for byte.
            String value = new String(buffer, position, (int) length, StandardCharsets.US_ASCII);
            position += (int) length;
            return value;
        }
        try {
            String value = StandardCharsets.UTF_8.newDecoder()
                    .onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT)
                    .decode(ByteBuffer.wrap(buffer, position, (int) length))
                    .toString();
            position += (int) length;
            return value;
        } catch (CharacterCodingException e) {
            throw new McapFormatException(where("invalid text in field " + field), recordOffset, recordType,
                    "UTF-8", "malformed bytes");
        }
    }

    private boolean isAscii(int from, int length) {
        for (int i = from; i < from + length; i++) {
            if (buffer[i] < 0) {
                return false;
            }
        }
        return true;
    }

    McapFormatException error(String problem, String expected, String actual) {
        return new McapFormatException(where(problem), recordOffset, recordType, expected, actual);
    }
}
