package spacetow.input;

import java.util.AbstractList;
import java.util.RandomAccess;

/**
 * An immutable list of input frames stored as one byte of {@link InputFrame#bits()} per update:
 * a script of the longest allowed length ({@link InputScriptParser#MAX_FRAMES} updates) takes 50 MB
 * rather than the 200 MB and more of a list of references.
 */
final class FrameList extends AbstractList<InputFrame> implements RandomAccess {
    private static final InputFrame[] BY_BITS = new InputFrame[1 << Control.values().length];

    static {
        for (int bits = 0; bits < BY_BITS.length; bits++) {
            BY_BITS[bits] = InputFrame.ofBits(bits);
        }
    }

    private final byte[] bits;

    /** {@code counts[i]} updates of {@code frameBits[i]}, for i below {@code runs}; {@code total} their sum. */
    FrameList(int[] counts, byte[] frameBits, int runs, int total) {
        bits = new byte[total];
        int at = 0;
        for (int i = 0; i < runs; i++) {
            java.util.Arrays.fill(bits, at, at + counts[i], frameBits[i]);
            at += counts[i];
        }
    }

    @Override
    public InputFrame get(int index) {
        return BY_BITS[bits[index]];
    }

    @Override
    public int size() {
        return bits.length;
    }
}
