package spacetow.desktop;

import java.awt.event.KeyAdapter;
import java.awt.event.KeyEvent;
import spacetow.input.Control;
import spacetow.input.InputFrame;

/**
 * Turns key events (event thread) into one {@link InputFrame} per update (simulation thread). A
 * control counts as held during an update when it is down when the update is sampled or was
 * pressed at any moment since the previous sample, so a tap shorter than an update is not lost;
 * auto-repeated presses of a held key change nothing.
 *
 * <p>Keys: left arrow or A = left (anticlockwise), right arrow or D = right (clockwise), up arrow
 * or W = thrust, space = tow; any other key is "other" (respawn after a crash), except the window's
 * own keys ({@link #isWindowKey}), which never reach the game.
 */
final class KeySampler extends KeyAdapter {
    private final boolean[] held = new boolean[Control.values().length];
    private final boolean[] pressedSince = new boolean[Control.values().length];

    /** The control {@code keyCode} stands for, or null for the window's own keys. */
    static Control control(int keyCode) {
        return switch (keyCode) {
            case KeyEvent.VK_LEFT, KeyEvent.VK_A, KeyEvent.VK_KP_LEFT -> Control.LEFT;
            case KeyEvent.VK_RIGHT, KeyEvent.VK_D, KeyEvent.VK_KP_RIGHT -> Control.RIGHT;
            case KeyEvent.VK_UP, KeyEvent.VK_W, KeyEvent.VK_KP_UP -> Control.THRUST;
            case KeyEvent.VK_SPACE -> Control.TOW;
            default -> isWindowKey(keyCode) || isModifier(keyCode) ? null : Control.OTHER;
        };
    }

    /**
     * Escape and P (pause), R (restart), H and F1 (keys), F3 (debug overlay), F5 (record from
     * here), F11 (fullscreen) and M (mute) belong to the window, not the game.
     */
    static boolean isWindowKey(int keyCode) {
        return switch (keyCode) {
            case KeyEvent.VK_ESCAPE, KeyEvent.VK_P, KeyEvent.VK_R, KeyEvent.VK_H, KeyEvent.VK_F1, KeyEvent.VK_F3,
                    KeyEvent.VK_F5, KeyEvent.VK_F11, KeyEvent.VK_M -> true;
            default -> false;
        };
    }

    private static boolean isModifier(int keyCode) {
        return keyCode == KeyEvent.VK_SHIFT || keyCode == KeyEvent.VK_CONTROL || keyCode == KeyEvent.VK_ALT
                || keyCode == KeyEvent.VK_META || keyCode == KeyEvent.VK_ALT_GRAPH || keyCode == KeyEvent.VK_UNDEFINED;
    }

    @Override
    public void keyPressed(KeyEvent e) {
        Control c = control(e.getKeyCode());
        if (c != null) {
            press(c);
        }
    }

    @Override
    public void keyReleased(KeyEvent e) {
        Control c = control(e.getKeyCode());
        if (c != null) {
            release(c);
        }
    }

    /**
     * A key went down. Only a key that was up counts as pressed since the last sample: the keyboard's
     * auto-repeat sends more presses of a key while it is held, and counting those would hold the
     * key one update past its release whenever a repeat came after the last sample.
     */
    synchronized void press(Control c) {
        if (!held[c.ordinal()]) {
            pressedSince[c.ordinal()] = true;
        }
        held[c.ordinal()] = true;
    }

    synchronized void release(Control c) {
        held[c.ordinal()] = false;
    }

    /** Forgets every key (focus lost, or resuming from the pause prompt), so none sticks down. */
    synchronized void clear() {
        for (int i = 0; i < held.length; i++) {
            held[i] = false;
            pressedSince[i] = false;
        }
    }

    /** The controls down now, without sampling (tests wait for a key to arrive before stepping). */
    synchronized InputFrame held() {
        InputFrame frame = InputFrame.NONE;
        for (Control c : Control.values()) {
            if (held[c.ordinal()]) {
                frame = frame.with(c);
            }
        }
        return frame;
    }

    /** The frame for the update about to run: held now or pressed since the last sample. */
    synchronized InputFrame sample() {
        InputFrame frame = InputFrame.NONE;
        for (Control c : Control.values()) {
            if (held[c.ordinal()] || pressedSince[c.ordinal()]) {
                frame = frame.with(c);
            }
            pressedSince[c.ordinal()] = false;
        }
        return frame;
    }
}
