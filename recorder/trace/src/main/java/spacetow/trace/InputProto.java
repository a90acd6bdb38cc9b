package spacetow.trace;

import spacetow.input.InputFrame;
import spacetow.trace.proto.Input;

/**
 * An {@code /input} message ({@code spacetow.Input}) encoded by hand as the generated code would
 * serialise it (a zero update or bits and a false key are left out). Written every update of a
 * game, so its room is reserved once and its tags are precomputed bytes.
 */
final class InputProto {
    private static final int UPDATE = ProtoBuffer.oneByteTag(Input.UPDATE_FIELD_NUMBER, ProtoBuffer.VARINT);
    private static final int BITS = ProtoBuffer.oneByteTag(Input.BITS_FIELD_NUMBER, ProtoBuffer.VARINT);
    private static final int LEFT = ProtoBuffer.oneByteTag(Input.LEFT_FIELD_NUMBER, ProtoBuffer.VARINT);
    private static final int RIGHT = ProtoBuffer.oneByteTag(Input.RIGHT_FIELD_NUMBER, ProtoBuffer.VARINT);
    private static final int THRUST = ProtoBuffer.oneByteTag(Input.THRUST_FIELD_NUMBER, ProtoBuffer.VARINT);
    private static final int TOW = ProtoBuffer.oneByteTag(Input.TOW_FIELD_NUMBER, ProtoBuffer.VARINT);
    private static final int OTHER = ProtoBuffer.oneByteTag(Input.OTHER_FIELD_NUMBER, ProtoBuffer.VARINT);
    /** The longest message: two tagged 10-byte varints and five tagged booleans. */
    private static final int MOST = 2 * 11 + 5 * 2;

    private InputProto() {
    }

    /** The frame that drove {@code update}, into {@code out} (cleared first). */
    static void encode(long update, InputFrame frame, ProtoBuffer out) {
        out.clear();
        out.reserve(MOST);
        if (update != 0) {
            out.putByte(UPDATE);
            out.putVarint(update);
        }
        int bits = frame.bits();
        if (bits != 0) {
            out.putByte(BITS);
            out.putVarint(bits);
        }
        key(LEFT, frame.left(), out);
        key(RIGHT, frame.right(), out);
        key(THRUST, frame.thrust(), out);
        key(TOW, frame.tow(), out);
        key(OTHER, frame.other(), out);
    }

    private static void key(int tag, boolean held, ProtoBuffer out) {
        if (held) {
            out.putByte(tag);
            out.putByte(1);
        }
    }
}
