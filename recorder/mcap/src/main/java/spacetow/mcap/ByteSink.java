package spacetow.mcap;

import java.nio.charset.StandardCharsets;
import java.util.Arrays;

/** A growable little-endian byte buffer that records are serialised into. */
final class ByteSink {
    private byte[] buffer;
    private int size;

    ByteSink(int initialCapacity) {
        buffer = new byte[Math.max(16, initialCapacity)];
    }

    int size() {
        return size;
    }

    byte[] array() {
        return buffer;
    }

    byte[] toByteArray() {
        return Arrays.copyOf(buffer, size);
    }

    void reset() {
        size = 0;
    }

    private void ensure(long extra) {
        long needed = size + extra;
        if (needed > Integer.MAX_VALUE - 8) {
            throw new IllegalArgumentException("record too large for one buffer: " + needed + " bytes");
        }
        if (needed > buffer.length) {
            buffer = Arrays.copyOf(buffer, (int) Math.min(Integer.MAX_VALUE - 8, Math.max(needed, 2L * buffer.length)));
        }
    }

    void u8(int value) {
        ensure(1);
        buffer[size++] = (byte) value;
    }

    void u16(int value) {
        ensure(2);
        buffer[size++] = (byte) value;
        buffer[size++] = (byte) (value >>> 8);
    }

    void u32(long value) {
        ensure(4);
        for (int i = 0; i < 4; i++) {
            buffer[size++] = (byte) (value >>> (8 * i));
        }
    }

    void u64(long value) {
        ensure(8);
        putU64(size, value);
        size += 8;
    }

    /** Overwrites eight bytes at {@code position} (used to fill in a length once it is known). */
    void putU64(int position, long value) {
        for (int i = 0; i < 8; i++) {
            buffer[position + i] = (byte) (value >>> (8 * i));
        }
    }

    /** Overwrites four bytes at {@code position}. */
    void putU32(int position, long value) {
        for (int i = 0; i < 4; i++) {
            buffer[position + i] = (byte) (value >>> (8 * i));
        }
    }

    void bytes(byte[] data) {
        bytes(data, 0, data.length);
    }

    void bytes(byte[] data, int offset, int length) {
        ensure(length);
        System.arraycopy(data, offset, buffer, size, length);
        size += length;
    }

    /** A uint32 byte length followed by the UTF-8 bytes. */
    void string(String value) {
        byte[] utf8 = value.getBytes(StandardCharsets.UTF_8);
        u32(utf8.length);
        bytes(utf8);
    }
}
