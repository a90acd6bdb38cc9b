package spacetow.desktop;

import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.JComponent;
import javax.swing.SwingUtilities;

/**
 * The component the game is drawn on. The simulation thread {@link #show}s each new frame; painting
 * draws whatever frame is latest and never waits for the simulation (no locks are shared, so
 * nothing can make a paint skip a body, which would show as flicker).
 */
final class GameCanvas extends JComponent {
    private static final long serialVersionUID = 1L;

    private final transient AtomicReference<ViewFrame> latest = new AtomicReference<>();
    private final transient SceneRenderer renderer = new SceneRenderer();
    private volatile transient RenderOptions options;
    private volatile transient Overlay overlay = Overlay.NONE;
    private final transient AtomicLong repaints = new AtomicLong();
    private volatile transient PaintListener painted;
    /** The frame of the last repaint asked for by {@link #show}. Written by the publishing thread only. */
    private transient ViewFrame repainted;

    /** A canvas made on the event thread, as Swing components must be; callable from any thread. */
    static GameCanvas create(RenderOptions options) {
        if (SwingUtilities.isEventDispatchThread()) {
            return new GameCanvas(options);
        }
        GameCanvas[] made = new GameCanvas[1];
        try {
            SwingUtilities.invokeAndWait(() -> made[0] = new GameCanvas(options));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while creating the game view", e);
        } catch (java.lang.reflect.InvocationTargetException e) {
            throw new IllegalStateException("could not create the game view: " + e.getCause(), e.getCause());
        }
        return made[0];
    }

    private GameCanvas(RenderOptions options) {
        this.options = options;
        setPreferredSize(new Dimension(960, 540));
        setFocusable(true);
        setDoubleBuffered(true);
    }

    /**
     * Publishes {@code frame} (any thread) and asks for a repaint when it draws a different
     * picture from the previous one: a window standing still costs no painting.
     */
    void show(ViewFrame frame) {
        latest.set(frame);
        // Against the frame last repainted, not the previous one: changes too small to see add up
        // until they can be seen, and then the picture is repainted.
        if (!frame.looksLike(repainted)) {
            repainted = frame;
            repaints.incrementAndGet();
            repaint();
        }
    }

    /** Sets what is drawn over the game view (any thread) and repaints. */
    void setOverlay(Overlay value) {
        overlay = value;
        repaints.incrementAndGet();
        repaint();
    }

    Overlay overlay() {
        return overlay;
    }

    /** Repaints asked for so far (tests and the idle benchmark check that a still window asks for none). */
    long repaintsRequested() {
        return repaints.get();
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
        repaints.incrementAndGet();
        repaint();
    }

    /** Called after each paint with its start and end ({@link System#nanoTime}): the frame-time benchmark listens. */
    void onPainted(PaintListener listener) {
        painted = listener;
    }

    /** Hears of each paint. */
    interface PaintListener {
        void painted(long startNanos, long endNanos);
    }

    @Override
    protected void paintComponent(Graphics g) {
        long start = System.nanoTime();
        renderer.paint((Graphics2D) g, getWidth(), getHeight(), latest.get(), options, overlay);
        PaintListener listener = painted;
        if (listener != null) {
            listener.painted(start, System.nanoTime());
        }
    }
}
