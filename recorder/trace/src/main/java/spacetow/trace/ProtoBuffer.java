package spacetow.trace;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.List;

/**
 * A reused buffer that Protobuf messages are encoded into field by field (the wire format of
 * protobuf.dev/programming-guides/encoding), for the messages written every update: it allocates
 * nothing once grown but the finished message's own array. Fields follow proto3's implicit
 * presence: a zero number, false, an empty string or a double whose bits are all zero is left
 * out, exactly as the generated code does, so a decoder sees the same message (-0.0 is written).
 *
 * <p>Nested messages: {@link #beginMessage} reserves room for the length and {@link #endMessage}
 * fills it in, moving the body when its length needs more than the reserved byte. A message
 * written every update whose length is known before its fields may instead {@link #reserve} room
 * once and write its tags, length and values through the unchecked {@code put} methods.
 */
final class ProtoBuffer {
    static final int VARINT = 0;
    static final int FIXED64 = 1;
    static final int LENGTH_DELIMITED = 2;
    /** Eight bytes of the array as one little-endian long: a fixed64 or double field's value in one store. */
    private static final VarHandle LITTLE_ENDIAN_LONG = MethodHandles.byteArrayViewVarHandle(long[].class,
            ByteOrder.LITTLE_ENDIAN);

    private byte[] bytes;
    private int size;

    /** A buffer for messages of every update: 4 KiB to start with. */
    ProtoBuffer() {
        this(1 << 12);
    }

    /** A buffer of {@code capacity} bytes to start with (a small one for bytes encoded once). */
    ProtoBuffer(int capacity) {
        bytes = new byte[capacity];
    }

    void clear() {
        size = 0;
    }

    byte[] toByteArray() {
        return Arrays.copyOf(bytes, size);
    }

    /** The encoded bytes so far: the first {@link #size()} of this array, valid until the next call. */
    byte[] array() {
        return bytes;
    }

    int size() {
        return size;
    }

    void uint64(int field, long value) {
        if (value != 0) {
            tag(field, VARINT);
            varint(value);
        }
    }

    void sint64(int field, long value) {
        if (value != 0) {
            tag(field, VARINT);
            varint((value << 1) ^ (value >> 63));
        }
    }

    void bool(int field, boolean value) {
        if (value) {
            tag(field, VARINT);
            varint(1);
        }
    }

    /** A uint32 field: the int's 32 bits as an unsigned varint, as the generated code writes it. */
    void uint32(int field, int value) {
        if (value != 0) {
            tag(field, VARINT);
            varint(value & 0xFFFF_FFFFL);
        }
    }

    /** An int32 field: a negative value is sign-extended to ten bytes, as Protobuf specifies. */
    void int32(int field, int value) {
        if (value != 0) {
            tag(field, VARINT);
            varint(value);
        }
    }

    /** A sint32 field, zigzag encoded. */
    void sint32(int field, int value) {
        if (value != 0) {
            tag(field, VARINT);
            varint(((value << 1) ^ (value >> 31)) & 0xFFFF_FFFFL);
        }
    }

    /** A repeated uint32 field, packed (proto3's default): one length-delimited run of varints; nothing when empty. */
    void packedUint32(int field, List<Integer> values) {
        if (values.isEmpty()) {
            return;
        }
        int length = 0;
        for (int v : values) {
            length += varintSize(v & 0xFFFF_FFFFL);
        }
        tag(field, LENGTH_DELIMITED);
        varint(length);
        for (int v : values) {
            varint(v & 0xFFFF_FFFFL);
        }
    }

    /** A repeated double field, packed: one length-delimited run of 8-byte values; nothing when empty. */
    void packedDoubles(int field, double[] values) {
        if (values.length == 0) {
            return;
        }
        tag(field, LENGTH_DELIMITED);
        varint(8L * values.length);
        for (double v : values) {
            raw64(Double.doubleToRawLongBits(v));
        }
    }

    void fixed64(int field, long value) {
        if (value != 0) {
            tag(field, FIXED64);
            raw64(value);
        }
    }

    void dbl(int field, double value) {
        fixed64(field, Double.doubleToRawLongBits(value));
    }

    /** A double that is written even when zero: a member of a oneof, whose presence is explicit. */
    void dblPresent(int field, double value) {
        tag(field, FIXED64);
        raw64(Double.doubleToRawLongBits(value));
    }

    /** A sint64 that is written even when zero (a oneof member). */
    void sint64Present(int field, long value) {
        tag(field, VARINT);
        varint((value << 1) ^ (value >> 63));
    }

    /** A string that is written even when empty (a oneof member). */
    void stringPresent(int field, String value) {
        tag(field, LENGTH_DELIMITED);
        stringBody(value);
    }

    /** A string that is written even when empty (a oneof member), from its UTF-8 bytes. */
    void utf8Present(int field, byte[] value) {
        tag(field, LENGTH_DELIMITED);
        varint(value.length);
        ensure(value.length);
        System.arraycopy(value, 0, bytes, size, value.length);
        size += value.length;
    }

    /** A string field from its UTF-8 bytes (callers keep repeated strings encoded). */
    void utf8(int field, byte[] value) {
        if (value.length > 0) {
            tag(field, LENGTH_DELIMITED);
            varint(value.length);
            ensure(value.length);
            System.arraycopy(value, 0, bytes, size, value.length);
            size += value.length;
        }
    }

    void string(int field, CharSequence value) {
        if (value.length() > 0) {
            tag(field, LENGTH_DELIMITED);
            stringBody(value);
        }
    }

    /**
     * Length and UTF-8 bytes of {@code value}: an ASCII text (every name, kind and role here)
     * is copied char by char without allocating, in one pass that also checks it; any other goes
     * through {@link String#getBytes}, which replaces an unpaired surrogate with '?' as the
     * generated code does, over the length written for the ASCII case.
     */
    private void stringBody(CharSequence value) {
        int n = value.length();
        int lengthAt = size;
        varint(n);
        ensure(n);
        int start = size;
        for (int i = 0; i < n; i++) {
            char c = value.charAt(i);
            if (c >= 0x80) {
                size = lengthAt;
                byte[] utf8 = value.toString().getBytes(StandardCharsets.UTF_8);
                varint(utf8.length);
                ensure(utf8.length);
                System.arraycopy(utf8, 0, bytes, size, utf8.length);
                size += utf8.length;
                return;
            }
            bytes[start + i] = (byte) c;
        }
        size = start + n;
    }

    /**
     * The array with room for {@code more} bytes after {@link #size()}, for a caller that writes
     * them itself ({@link Wire}) and then moves the end to where it stopped ({@link #advanceTo}).
     */
    byte[] room(int more) {
        ensure(more);
        return bytes;
    }

    /** Ends the message at {@code end}, after bytes written into {@link #room}'s array. */
    void advanceTo(int end) {
        size = end;
    }

    /** Appends fields encoded earlier (by another buffer's {@link #toByteArray}) as they are. */
    void raw(byte[] fields) {
        ensure(fields.length);
        System.arraycopy(fields, 0, bytes, size, fields.length);
        size += fields.length;
    }

    /**
     * The tag and length of a nested message field whose {@code length} the caller computed before
     * writing its fields (with {@link #fieldSize}, {@link #doubleSize}): nothing is moved afterwards,
     * unlike {@link #beginMessage}, whose body moves when its length needs more than one byte.
     */
    void lengthPrefix(int field, int length) {
        tag(field, LENGTH_DELIMITED);
        varint(length);
    }

    /** The bytes a length-delimited field of {@code length} takes, tag included (a field number below 16). */
    static int fieldSize(int length) {
        return 1 + varintSize(length) + length;
    }

    /** The bytes {@link #dbl} writes for {@code value} (a field number below 16): none for +0.0. */
    static int doubleSize(double value) {
        return Double.doubleToRawLongBits(value) == 0 ? 0 : 9;
    }

    /** The bytes {@link #uint64} writes for {@code value} (a field number below 16): none for 0. */
    static int uint64Size(long value) {
        return value == 0 ? 0 : 1 + varintSize(value);
    }

    /** Starts a nested message field; returns the mark to hand to {@link #endMessage}. */
    int beginMessage(int field) {
        tag(field, LENGTH_DELIMITED);
        ensure(1);
        size++;
        return size;
    }

    void endMessage(int mark) {
        int length = size - mark;
        int lengthSize = varintSize(length);
        if (lengthSize > 1) {
            ensure(lengthSize - 1);
            System.arraycopy(bytes, mark, bytes, mark + lengthSize - 1, length);
            size += lengthSize - 1;
        }
        int at = mark - 1;
        long v = length;
        while ((v & ~0x7FL) != 0) {
            bytes[at++] = (byte) ((v & 0x7F) | 0x80);
            v >>>= 7;
        }
        bytes[at] = (byte) v;
    }

    private void tag(int field, int wireType) {
        varint(((long) field << 3) | wireType);
    }

    private void varint(long value) {
        ensure(10);
        if ((value & ~0x7FL) == 0) {
            // Most varints here are one byte: every tag, small lengths, counts and ids.
            bytes[size++] = (byte) value;
            return;
        }
        long v = value;
        while ((v & ~0x7FL) != 0) {
            bytes[size++] = (byte) ((v & 0x7F) | 0x80);
            v >>>= 7;
        }
        bytes[size++] = (byte) v;
    }

    private void raw64(long value) {
        ensure(8);
        LITTLE_ENDIAN_LONG.set(bytes, size, value);
        size += 8;
    }

    static int varintSize(long value) {
        int n = 1;
        long v = value;
        while ((v & ~0x7FL) != 0) {
            v >>>= 7;
            n++;
        }
        return n;
    }

    private void ensure(int more) {
        if (size + more > bytes.length) {
            bytes = Arrays.copyOf(bytes, Math.max(bytes.length * 2, size + more));
        }
    }
}
