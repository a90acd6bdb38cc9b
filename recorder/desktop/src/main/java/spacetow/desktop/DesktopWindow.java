package spacetow.desktop;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.GraphicsDevice;
import java.awt.Rectangle;
import java.awt.event.FocusAdapter;
import java.awt.event.FocusEvent;
import java.awt.event.KeyAdapter;
import java.awt.event.KeyEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import javax.swing.JFrame;
import javax.swing.SwingUtilities;
import javax.swing.WindowConstants;

/**
 * The resizable window around a {@link GameCanvas}, shared by the game and the trace viewer: the
 * custom icon, F3 toggles the debug overlay, M mutes and F11 toggles fullscreen. Every other key,
 * and the close button, are the {@link Controller}'s: the window never asks anything in a dialog,
 * so nothing covers the game.
 */
final class DesktopWindow {
    /** What the window asks of the game or viewer behind it (all called on the event thread). */
    interface Controller {
        /** The window's close button: the controller quits (through {@link #close}) when it is ready. */
        void closeRequested();

        /** Mute toggled; returns whether sound is now muted. */
        boolean toggleMute();

        /** A key the window does not handle itself. */
        void keyPressed(KeyEvent e);
    }

    private final JFrame frame;
    private final GameCanvas canvas;
    private final Controller controller;
    private final CountDownLatch closed = new CountDownLatch(1);
    private Rectangle windowedBounds;

    private DesktopWindow(String title, GameCanvas canvas, Controller controller) {
        this.canvas = canvas;
        this.controller = controller;
        frame = new JFrame(title);
        frame.setIconImages(GameIcon.images());
        frame.setDefaultCloseOperation(WindowConstants.DO_NOTHING_ON_CLOSE);
        frame.setResizable(true);
        frame.setMinimumSize(new Dimension(320, 200));
        frame.getContentPane().setBackground(java.awt.Color.BLACK);
        frame.getContentPane().add(canvas, BorderLayout.CENTER);
        frame.addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosing(WindowEvent e) {
                controller.closeRequested();
            }
        });
        canvas.addKeyListener(new KeyAdapter() {
            @Override
            public void keyPressed(KeyEvent e) {
                windowKey(e);
            }
        });
        // Tab must reach the game, not move the focus.
        canvas.setFocusTraversalKeysEnabled(false);
        frame.pack();
        frame.setLocationRelativeTo(null);
    }

    /** Creates and shows the window on the event thread; returns once it is visible. */
    static DesktopWindow open(String title, GameCanvas canvas, Controller controller) {
        DesktopWindow[] made = new DesktopWindow[1];
        try {
            SwingUtilities.invokeAndWait(() -> {
                made[0] = new DesktopWindow(title, canvas, controller);
                made[0].frame.setVisible(true);
                canvas.requestFocusInWindow();
            });
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while opening the window", e);
        } catch (java.lang.reflect.InvocationTargetException e) {
            throw new IllegalStateException("could not open the window: " + e.getCause(), e.getCause());
        }
        return made[0];
    }

    /** Adds a listener that forgets held keys when the window loses focus. */
    void onFocusLost(Runnable action) {
        canvas.addFocusListener(new FocusAdapter() {
            @Override
            public void focusLost(FocusEvent e) {
                action.run();
            }
        });
    }

    private void windowKey(KeyEvent e) {
        switch (e.getKeyCode()) {
            case KeyEvent.VK_F3 -> canvas.setOptions(canvas.options().withDebug(!canvas.options().debug()));
            case KeyEvent.VK_M -> canvas.setOptions(canvas.options().withMuted(controller.toggleMute()));
            case KeyEvent.VK_F11 -> toggleFullscreen();
            default -> controller.keyPressed(e);
        }
    }

    /** Fullscreen on the window's screen, or back to the window it was. Event thread. */
    void toggleFullscreen() {
        GraphicsDevice device = frame.getGraphicsConfiguration().getDevice();
        if (device.getFullScreenWindow() == frame) {
            device.setFullScreenWindow(null);
            if (windowedBounds != null) {
                frame.setBounds(windowedBounds);
            }
        } else {
            windowedBounds = frame.getBounds();
            device.setFullScreenWindow(frame);
        }
        canvas.requestFocusInWindow();
    }

    boolean isFullscreen() {
        return frame.getGraphicsConfiguration().getDevice().getFullScreenWindow() == frame;
    }

    /** Closes the window; {@link #awaitClosed} returns. Any thread. */
    void close() {
        SwingUtilities.invokeLater(() -> {
            GraphicsDevice device = frame.getGraphicsConfiguration().getDevice();
            if (device.getFullScreenWindow() == frame) {
                device.setFullScreenWindow(null);
            }
            frame.dispose();
            closed.countDown();
        });
    }

    /** Blocks until the window is closed. */
    void awaitClosed() throws InterruptedException {
        closed.await();
    }

    /** Waits up to {@code millis} for the window to close; true if it did. */
    boolean awaitClosed(long millis) throws InterruptedException {
        return closed.await(millis, TimeUnit.MILLISECONDS);
    }

    JFrame frame() {
        return frame;
    }
}
