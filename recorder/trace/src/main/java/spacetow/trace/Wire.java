package spacetow.trace;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;

/**
 * Protobuf fields stored straight into an array at a position, for messages whose length is
 * computed before they are written ({@link ProtoBuffer#room}): each method writes one field at
 * {@code at} and returns the position after it, so a whole entity or point is written with one
 * capacity check and its position kept in a local variable, not one check and one field update
 * per value. Field numbers are below 16 (one-byte tags); implicit presence as in
 * {@link ProtoBuffer}: a zero number or a double whose bits are all zero is left out.
 */
final class Wire {
    private static final int VARINT = 0;
    private static final int FIXED64 = 1;
    private static final int LENGTH_DELIMITED = 2;
    private static final VarHandle LITTLE_ENDIAN_LONG = MethodHandles.byteArrayViewVarHandle(long[].class,
            ByteOrder.LITTLE_ENDIAN);

    private Wire() {
    }

    /** The tag and length of a nested message (or string) of {@code length} bytes. */
    static int lengthPrefix(byte[] into, int at, int field, int length) {
        into[at] = (byte) (field << 3 | LENGTH_DELIMITED);
        return varint(into, at + 1, length);
    }

    static int uint64(byte[] into, int at, int field, long value) {
        if (value == 0) {
            return at;
        }
        into[at] = (byte) (field << 3 | VARINT);
        return varint(into, at + 1, value);
    }

    /** A double field: tag and the value's bits as one little-endian store; nothing for +0.0. */
    static int dbl(byte[] into, int at, int field, double value) {
        long bits = Double.doubleToRawLongBits(value);
        if (bits == 0) {
            return at;
        }
        into[at] = (byte) (field << 3 | FIXED64);
        LITTLE_ENDIAN_LONG.set(into, at + 1, bits);
        return at + 9;
    }

    /** A string field from its UTF-8 bytes; nothing when empty. */
    static int utf8(byte[] into, int at, int field, byte[] value) {
        if (value.length == 0) {
            return at;
        }
        return raw(into, lengthPrefix(into, at, field, value.length), value);
    }

    /** Fields encoded earlier, copied as they are. */
    static int raw(byte[] into, int at, byte[] fields) {
        System.arraycopy(fields, 0, into, at, fields.length);
        return at + fields.length;
    }

    private static int varint(byte[] into, int at, long value) {
        int p = at;
        long v = value;
        while ((v & ~0x7FL) != 0) {
            into[p++] = (byte) ((v & 0x7F) | 0x80);
            v >>>= 7;
        }
        into[p] = (byte) v;
        return p + 1;
    }
}
