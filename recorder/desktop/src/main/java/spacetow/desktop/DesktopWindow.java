package spacetow.desktop;

import java.awt.BorderLayout;
import java.awt.Dimension;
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
 * custom icon, Escape or the close button pauses and asks whether to quit, F3 toggles the debug
 * overlay and M mutes. What pausing, quitting and other keys mean is the {@link Controller}'s.
 */
final class DesktopWindow {
    /** What the window asks of the game or viewer behind it (all called on the event thread). */
    interface Controller {
        void pause();

        void resume();

        /** The player chose to quit: stop the simulation and sound. */
        void quit();

        /** Mute toggled; returns whether sound is now muted. */
        boolean toggleMute();

        /** A key the window does not handle itself. */
        default void keyPressed(KeyEvent e) {
        }
    }

    private final JFrame frame;
    private final GameCanvas canvas;
    private final Controller controller;
    private final String question;
    private final CountDownLatch closed = new CountDownLatch(1);
    private boolean asking;

    private DesktopWindow(String title, GameCanvas canvas, Controller controller, String question) {
        this.canvas = canvas;
        this.controller = controller;
        this.question = question;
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
                askToQuit();
            }
        });
        canvas.addKeyListener(new KeyAdapter() {
            @Override
            public void keyPressed(KeyEvent e) {
                windowKey(e);
            }
        });
        frame.pack();
        frame.setLocationRelativeTo(null);
    }

    /** Creates and shows the window on the event thread; returns once it is visible. */
    static DesktopWindow open(String title, GameCanvas canvas, Controller controller, String question) {
        DesktopWindow[] made = new DesktopWindow[1];
        try {
            SwingUtilities.invokeAndWait(() -> {
                made[0] = new DesktopWindow(title, canvas, controller, question);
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
            case KeyEvent.VK_ESCAPE -> SwingUtilities.invokeLater(this::askToQuit);
            case KeyEvent.VK_F3 -> canvas.setOptions(canvas.options().withDebug(!canvas.options().debug()));
            case KeyEvent.VK_M -> canvas.setOptions(canvas.options().withMuted(controller.toggleMute()));
            default -> controller.keyPressed(e);
        }
    }

    /** Pauses, asks, then quits or resumes. Event thread only; a second request while asking is ignored. */
    void askToQuit() {
        if (asking || closed.getCount() == 0) {
            return;
        }
        asking = true;
        controller.pause();
        boolean quit = QuitPrompt.ask(frame, question);
        asking = false;
        if (quit) {
            controller.quit();
            frame.dispose();
            closed.countDown();
        } else {
            controller.resume();
            canvas.requestFocusInWindow();
        }
    }

    /** Closes the window without asking (the simulation failed); {@link #awaitClosed} returns. Any thread. */
    void closeNow() {
        SwingUtilities.invokeLater(() -> {
            frame.dispose();
            closed.countDown();
        });
    }

    /** Blocks until the player has quit. */
    void awaitClosed() throws InterruptedException {
        closed.await();
    }

    /** Waits up to {@code millis} for the player to quit; true if they did. */
    boolean awaitClosed(long millis) throws InterruptedException {
        return closed.await(millis, TimeUnit.MILLISECONDS);
    }

    JFrame frame() {
        return frame;
    }
}
