package spacetow.input;

/**
 * The controls held during one update: the only thing a player can feed into a game session.
 * {@code other} stands for any key that is not one of the four game controls; together with them
 * it makes up "any key", which respawns the ship after a crash.
 *
 * @param left   rotate anticlockwise (left arrow or A)
 * @param right  rotate clockwise (right arrow or D)
 * @param thrust fire the engine along the ship's heading (up arrow or W)
 * @param tow    attach the tow rope when close to the payload (space)
 * @param other  some other key is held
 */
public record InputFrame(boolean left, boolean right, boolean thrust, boolean tow, boolean other) {
    /** No key held. */
    public static final InputFrame NONE = new InputFrame(false, false, false, false, false);
    /** Every control in declaration order, once: {@code Control.values()} copies its array on every call. */
    private static final Control[] CONTROLS = Control.values();

    /** True when any key at all is held. */
    public boolean anyKey() {
        return left || right || thrust || tow || other;
    }

    /** True when a key that moves the ship (rotate or thrust) is held. */
    public boolean directional() {
        return left || right || thrust;
    }

    /** This frame with {@code control} held as well. */
    public InputFrame with(Control control) {
        return new InputFrame(
                left || control == Control.LEFT,
                right || control == Control.RIGHT,
                thrust || control == Control.THRUST,
                tow || control == Control.TOW,
                other || control == Control.OTHER);
    }

    /** True when {@code control} is held in this frame. */
    public boolean holds(Control control) {
        return switch (control) {
            case LEFT -> left;
            case RIGHT -> right;
            case THRUST -> thrust;
            case TOW -> tow;
            case OTHER -> other;
        };
    }

    /** The bits of this frame, one per {@link Control} in declaration order (compact form for traces). */
    public int bits() {
        int bits = 0;
        for (Control c : CONTROLS) {
            if (holds(c)) {
                bits |= 1 << c.ordinal();
            }
        }
        return bits;
    }

    /** The frame whose {@link #bits()} are {@code bits}; rejects bits outside the five controls. */
    public static InputFrame ofBits(int bits) {
        if ((bits & ~((1 << CONTROLS.length) - 1)) != 0) {
            throw new IllegalArgumentException("input frame bits must be within 0..31 but was " + bits);
        }
        InputFrame frame = NONE;
        for (Control c : CONTROLS) {
            if ((bits & (1 << c.ordinal())) != 0) {
                frame = frame.with(c);
            }
        }
        return frame;
    }
}
