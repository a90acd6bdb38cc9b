package spacetow.trace;

import spacetow.input.InputFrame;
import spacetow.trace.proto.Input;

/**
 * An {@code /input} message ({@code spacetow.Input}) encoded by hand as the generated code would
 * serialise it (a zero update or bits and a false key are left out). Written every update of a
 * game, so its room is made once and its fields written straight into it ({@link Wire}).
 */
final class InputProto {
    /** The longest message: two tagged 10-byte varints and five tagged booleans. */
    private static final int MOST = 2 * 11 + 5 * 2;

    private InputProto() {
    }

    /** The frame that drove {@code update}, into {@code out} (cleared first). */
    static void encode(long update, InputFrame frame, ProtoBuffer out) {
        out.clear();
        byte[] bytes = out.room(MOST);
        int p = Wire.uint64(bytes, out.size(), Input.UPDATE_FIELD_NUMBER, update);
        p = Wire.uint64(bytes, p, Input.BITS_FIELD_NUMBER, frame.bits());
        p = key(bytes, p, Input.LEFT_FIELD_NUMBER, frame.left());
        p = key(bytes, p, Input.RIGHT_FIELD_NUMBER, frame.right());
        p = key(bytes, p, Input.THRUST_FIELD_NUMBER, frame.thrust());
        p = key(bytes, p, Input.TOW_FIELD_NUMBER, frame.tow());
        out.advanceTo(key(bytes, p, Input.OTHER_FIELD_NUMBER, frame.other()));
    }

    private static int key(byte[] bytes, int at, int field, boolean held) {
        return Wire.uint64(bytes, at, field, held ? 1 : 0);
    }
}
