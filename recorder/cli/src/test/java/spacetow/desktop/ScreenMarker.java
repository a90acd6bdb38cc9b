package spacetow.desktop;

import java.awt.Color;
import java.awt.Component;
import java.awt.Graphics;
import java.awt.Point;
import java.awt.image.BufferedImage;
import javax.swing.JComponent;
import javax.swing.JRootPane;
import javax.swing.SwingUtilities;

/**
 * A small pattern of four exact colours drawn over a component's top-left corner (on its window's
 * glass pane), so a capture of the whole screen shows where the component really is. AWT's
 * {@code getLocationOnScreen} cannot be trusted for this: on a freshly started X server with no
 * window manager it has been seen to report a window at (0, 0) that the server showed at
 * (320, 230), for the rest of the run. Drawing and searching the pattern asks the screen itself.
 */
final class ScreenMarker extends JComponent {
    private static final long serialVersionUID = 1L;
    /** Side of each of the four squares, in pixels. */
    static final int CELL = 3;
    /** Colours no picture of the game uses, top-left, top-right, bottom-left, bottom-right. */
    private static final int[] COLOURS = {0xf00df0, 0x0df00d, 0x123456, 0xfedcba};

    private final transient Component target;

    private ScreenMarker(Component target) {
        this.target = target;
        setOpaque(false);
        setFocusable(false);
    }

    /** Shows a marker over {@code target}'s corner, replacing its window's glass pane. Event thread. */
    static ScreenMarker drawOver(Component target) {
        JRootPane root = SwingUtilities.getRootPane(target);
        ScreenMarker marker = new ScreenMarker(target);
        root.setGlassPane(marker);
        marker.setVisible(true);
        marker.repaint();
        return marker;
    }

    /** Removes the marker again (the window repaints what it covered). Event thread. */
    void withdraw() {
        setVisible(false);
        SwingUtilities.getRootPane(target).repaint();
    }

    @Override
    protected void paintComponent(Graphics g) {
        Point corner = SwingUtilities.convertPoint(target, 0, 0, this);
        for (int i = 0; i < COLOURS.length; i++) {
            g.setColor(new Color(COLOURS[i]));
            g.fillRect(corner.x + (i % 2) * CELL, corner.y + (i / 2) * CELL, CELL, CELL);
        }
    }

    /**
     * Where the marker's top-left pixel is in {@code screen}, offset by {@code origin} (the
     * screen position of the capture's own top-left pixel), or null when the capture does not show
     * the whole marker exactly once.
     */
    static Point find(BufferedImage screen, Point origin) {
        Point found = null;
        for (int y = 0; y + 2 * CELL <= screen.getHeight(); y++) {
            for (int x = 0; x + 2 * CELL <= screen.getWidth(); x++) {
                if (rgb(screen, x, y) == COLOURS[0] && isMarkerAt(screen, x, y)) {
                    if (found != null) {
                        return null;
                    }
                    found = new Point(origin.x + x, origin.y + y);
                }
            }
        }
        return found;
    }

    /** True when any pixel of the marker is still shown with its top-left at {@code (x, y)} of {@code image}. */
    static boolean anyOfItAt(BufferedImage image, int x, int y) {
        for (int i = 0; i < COLOURS.length; i++) {
            int cx = x + (i % 2) * CELL;
            int cy = y + (i / 2) * CELL;
            if (cx < image.getWidth() && cy < image.getHeight() && rgb(image, cx, cy) == COLOURS[i]) {
                return true;
            }
        }
        return false;
    }

    private static boolean isMarkerAt(BufferedImage screen, int x, int y) {
        for (int i = 0; i < COLOURS.length; i++) {
            int left = x + (i % 2) * CELL;
            int top = y + (i / 2) * CELL;
            for (int dy = 0; dy < CELL; dy++) {
                for (int dx = 0; dx < CELL; dx++) {
                    if (rgb(screen, left + dx, top + dy) != COLOURS[i]) {
                        return false;
                    }
                }
            }
        }
        return true;
    }

    private static int rgb(BufferedImage image, int x, int y) {
        return image.getRGB(x, y) & 0xffffff;
    }
}
