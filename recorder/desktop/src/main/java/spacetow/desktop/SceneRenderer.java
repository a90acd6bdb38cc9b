package spacetow.desktop;

import spacetow.desktop.draw.Graphics2DDebugDraw;
import crappy.draw.Layer;
import crappy.draw.ScreenTransform;
import crappy.draw.SnapshotPainter;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.util.EnumSet;

/**
 * Draws one {@link ViewFrame} into any area: bars around the fixed-aspect view, the level's
 * backdrop, the bodies, the debug overlay when asked, and the HUD. The same code paints the window
 * and the headless {@code render} command, so a rendered PNG looks like the game.
 *
 * <p>Not thread-safe (it caches the last level's backdrop); each window or command owns one.
 */
final class SceneRenderer {
    private static final Color BARS = Color.BLACK;
    private Backdrop backdrop;
    private Rock rock;
    private ViewFrame rockFrame;

    /** Paints {@code frame} over the whole {@code width × height} area of {@code g}. */
    void paint(Graphics2D g, int width, int height, ViewFrame frame, RenderOptions options) {
        paint(g, width, height, frame, options, Overlay.NONE);
    }

    /** As above, with {@code overlay} drawn over the view last. */
    void paint(Graphics2D g, int width, int height, ViewFrame frame, RenderOptions options, Overlay overlay) {
        g.setColor(BARS);
        g.fillRect(0, 0, width, height);
        if (frame == null) {
            return;
        }
        Viewport view = Viewport.fit(width, height);
        Graphics2D v = (Graphics2D) g.create(view.x(), view.y(), view.width(), view.height());
        try {
            v.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            v.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            v.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
            ScreenTransform t = options.fitLevel()
                    ? ScreenTransform.fit(frame.levelBounds(), view.width(), view.height(), Math.max(4, view.height() / 40))
                    : view.transform(frame.camera());
            backdrop(frame).paint(v, t);
            WorldPainter.paint(v, t, frame, rock(frame));
            if (options.debug()) {
                SnapshotPainter.paint(frame.world(), new Graphics2DDebugDraw(v, t, EnumSet.allOf(Layer.class)));
            }
            if (options.hud()) {
                Hud.paint(v, view.width(), view.height(), frame, options);
            }
            overlay.paint(v, view.width(), view.height());
        } finally {
            v.dispose();
        }
    }

    /** A new {@code width × height} image of {@code frame}. */
    BufferedImage image(int width, int height, ViewFrame frame, RenderOptions options) {
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        try {
            paint(g, width, height, frame, options);
        } finally {
            g.dispose();
        }
        return image;
    }

    /** The level's rock, worked out again only when the level changes (its title or bounds). */
    private Rock rock(ViewFrame frame) {
        if (rock == null || !rockFrame.levelTitle().equals(frame.levelTitle())
                || !rockFrame.levelBounds().equals(frame.levelBounds())) {
            rock = Rock.of(frame.world(), frame.levelBounds());
            rockFrame = frame;
        }
        return rock;
    }

    private Backdrop backdrop(ViewFrame frame) {
        if (backdrop == null || !backdrop.isFor(frame.background(), frame.levelBounds())) {
            backdrop = new Backdrop(frame.background(), frame.levelBounds());
        }
        return backdrop;
    }
}
