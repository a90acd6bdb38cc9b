package spacetow.desktop;

import java.awt.Graphics2D;

/**
 * Something the window draws over the game view (title screen, keys, pause banner, outcome,
 * timeline). Overlays are immutable values: a new one is set whenever what it shows changes, so
 * the canvas repaints only then.
 */
interface Overlay {
    Overlay NONE = (g, width, height) -> { };

    /** Paints into the game view of {@code width × height} pixels. */
    void paint(Graphics2D g, int width, int height);

    /** This overlay, then {@code other} on top. */
    default Overlay then(Overlay other) {
        return (g, width, height) -> {
            paint(g, width, height);
            other.paint(g, width, height);
        };
    }
}
