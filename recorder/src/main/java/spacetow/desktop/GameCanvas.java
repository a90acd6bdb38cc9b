package spacetow.desktop;

import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.JComponent;

/**
 * The component the game is drawn on. The simulation thread {@link #show}s each new frame; painting
 * draws whatever frame is latest and never waits for the simulation (no locks are shared, so
 * nothing can make a paint skip a body: the seed's flicker bug).
 */
final class GameCanvas extends JComponent {
    private static final long serialVersionUID = 1L;

    private final transient AtomicReference<ViewFrame> latest = new AtomicReference<>();
    private final transient SceneRenderer renderer = new SceneRenderer();
    private volatile transient RenderOptions options;

    GameCanvas(RenderOptions options) {
        this.options = options;
        setPreferredSize(new Dimension(960, 540));
        setFocusable(true);
        setDoubleBuffered(true);
    }

    /** Publishes {@code frame} (any thread) and asks for a repaint. */
    void show(ViewFrame frame) {
        latest.set(frame);
        repaint();
    }

    /** The frame painted next (null before the first). */
    ViewFrame latest() {
        return latest.get();
    }

    RenderOptions options() {
        return options;
    }

    void setOptions(RenderOptions value) {
        options = value;
        repaint();
    }

    @Override
    protected void paintComponent(Graphics g) {
        renderer.paint((Graphics2D) g, getWidth(), getHeight(), latest.get(), options);
    }
}
