package spacetow.desktop;

import java.awt.Component;
import java.awt.Container;
import java.awt.Dimension;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.function.BooleanSupplier;
import javax.imageio.ImageIO;
import javax.swing.JFrame;
import javax.swing.SwingUtilities;

/**
 * The {@link Robot} side of the window tests: focus, key presses, resizing, screenshots taken once
 * the screen is stable, waiting for a condition and checking one, each printing a line for the log.
 */
final class WindowRobot {
    static final long TIMEOUT_MS = 30_000;
    /** How far apart the two captures are that must find the window at the same place. */
    static final long SETTLE_MS = 100;
    /** The time between two captures of a stable capture. */
    static final long CAPTURE_GAP_MS = 100;
    /** How long a stable capture may try before it fails. */
    static final long CAPTURE_DEADLINE_MS = 20_000;
    /** A wait for the event queue longer than this is logged. */
    private static final long SLOW_IDLE_MS = 500;

    private final Robot robot;

    WindowRobot() throws Exception {
        this.robot = new Robot();
        this.robot.setAutoDelay(0);
    }

    Robot robot() {
        return robot;
    }

    void focus(JFrame frame, Component target) throws Exception {
        Point p = locate(target);
        DriverLog.step("clicking the canvas for keyboard focus");
        robot.mouseMove(p.x + target.getWidth() / 2, p.y + target.getHeight() / 2);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        SwingUtilities.invokeAndWait(() -> {
            frame.toFront();
            target.requestFocusInWindow();
        });
        await("the game has keyboard focus", target::isFocusOwner);
    }

    /**
     * Presses and releases {@code key}. It does not wait for the event queue to empty: every
     * press is followed by a wait for its effect, and while the window animates (the viewer
     * playing) the queue is never empty, so the robot would wait out AWT's own limit of 10 s.
     */
    void press(int key) {
        DriverLog.step("pressing " + java.awt.event.KeyEvent.getKeyText(key));
        robot.keyPress(key);
        robot.keyRelease(key);
    }

    /**
     * {@link Robot#waitForIdle}, logged when slow: it returns once the event queue is empty, or
     * after AWT's own time limit when something keeps posting events.
     */
    private void idle(String where) {
        long start = System.nanoTime();
        robot.waitForIdle();
        long millis = (System.nanoTime() - start) / 1_000_000;
        if (millis >= SLOW_IDLE_MS) {
            DriverLog.line("slow: waiting for the event queue to empty " + where + " took " + millis + " ms");
        }
    }

    void resize(JFrame frame, int width, int height) throws Exception {
        DriverLog.step("resizing the window to " + width + " × " + height);
        SwingUtilities.invokeAndWait(() -> {
            frame.setSize(width, height);
            frame.validate();
        });
        await("the window is " + width + " × " + height, () -> frame.getSize().equals(new Dimension(width, height)));
        idle("after resizing");
    }

    /**
     * The canvas as it is on the screen, once everything asked for has been painted: captured until
     * two captures in a row agree, since the X server may still be showing what was there before
     * (a loaded machine delays the window's pixels reaching the screen).
     */
    void screenshot(GameCanvas canvas, Path file) throws Exception {
        BufferedImage image = stableCapture(canvas, file.getFileName().toString());
        ImageIO.write(image, "png", file.toFile());
        DriverLog.line("screenshot " + file.getFileName() + " " + image.getWidth() + "x" + image.getHeight());
    }

    /**
     * The canvas captured from where the screen shows it ({@link #locate}) until two captures
     * {@value #CAPTURE_GAP_MS} ms apart agree; fails naming {@code what} and the last difference
     * when none have agreed after {@value #CAPTURE_DEADLINE_MS} ms (something on the screen keeps
     * changing).
     */
    BufferedImage stableCapture(GameCanvas canvas, String what) throws Exception {
        Point at = locate(canvas);
        DriverLog.step("capturing " + what + " until two captures agree");
        long end = System.currentTimeMillis() + CAPTURE_DEADLINE_MS;
        BufferedImage image = capture(canvas, at);
        int captures = 1;
        while (true) {
            Thread.sleep(CAPTURE_GAP_MS);
            BufferedImage again = capture(canvas, at);
            captures++;
            String difference = difference(image, again);
            if (difference == null) {
                break;
            }
            if (System.currentTimeMillis() > end) {
                throw new AssertionError("capturing " + what + ": no two captures in a row agreed in " + captures
                        + " captures over " + CAPTURE_DEADLINE_MS / 1000 + " s; the last two differ in " + difference);
            }
            image = again;
        }
        DriverLog.line("captured " + what + " " + captures + " times, the last two agree");
        return image;
    }

    private BufferedImage capture(GameCanvas canvas, Point at) throws Exception {
        Dimension[] size = new Dimension[1];
        idle("before a capture");
        SwingUtilities.invokeAndWait(() -> {
            canvas.paintImmediately(0, 0, canvas.getWidth(), canvas.getHeight());
            java.awt.Toolkit.getDefaultToolkit().sync();
            size[0] = canvas.getSize();
        });
        idle("after painting for a capture");
        return robot.createScreenCapture(new Rectangle(at, size[0]));
    }

    /**
     * Where {@code target}'s top-left pixel is on the screen, asked of the screen rather than of AWT
     * (see {@link ScreenMarker}): a marker is drawn over the corner and searched in captures of the
     * whole screen until two captures {@value #SETTLE_MS} ms apart find it at the same place, so a
     * window still being mapped or moved is waited for; then the marker is removed, and its
     * removal seen on the screen, before the position is returned.
     */
    Point locate(Component target) throws Exception {
        DriverLog.step("locating the canvas on the screen by the marker over its corner");
        ScreenMarker[] marker = new ScreenMarker[1];
        SwingUtilities.invokeAndWait(() -> marker[0] = ScreenMarker.drawOver(target));
        Rectangle screen = new Rectangle(java.awt.Toolkit.getDefaultToolkit().getScreenSize());
        long end = System.currentTimeMillis() + TIMEOUT_MS;
        Point previous = null;
        Point seen = null;
        int scans = 0;
        while (seen == null || !seen.equals(previous)) {
            if (System.currentTimeMillis() > end) {
                throw new AssertionError("the marker drawn over the window's corner never settled on the screen"
                        + " (last found at " + seen + ")");
            }
            previous = seen;
            // No wait for the event queue to empty here: the search itself sees when the marker
            // is on the screen, and a window that animates (the viewer playing) keeps the queue
            // busy, so that wait would last AWT's own limit of 10 s on each search.
            Thread.sleep(SETTLE_MS);
            seen = ScreenMarker.find(robot.createScreenCapture(screen), screen.getLocation());
            scans++;
        }
        Point at = seen;
        Point[] reported = new Point[1];
        SwingUtilities.invokeAndWait(() -> {
            marker[0].withdraw();
            reported[0] = target.getLocationOnScreen();
        });
        Rectangle corner = new Rectangle(at.x, at.y, 2 * ScreenMarker.CELL, 2 * ScreenMarker.CELL);
        awaitQuietly(() -> !ScreenMarker.anyOfItAt(robot.createScreenCapture(corner), 0, 0),
                "the marker over the window's corner at " + at + " was never removed from the screen");
        if (!reported[0].equals(at)) {
            DriverLog.line("note: the screen shows the window's content at (" + at.x + ", " + at.y
                    + "), AWT reports (" + reported[0].x + ", " + reported[0].y + ")");
        }
        DriverLog.line("located the canvas at (" + at.x + ", " + at.y + ") in " + scans + " screen captures");
        return at;
    }

    /** True when the middle fifth of both pictures (where the camera keeps the ship) is the same. */
    static boolean sameMiddle(BufferedImage a, BufferedImage b) {
        int w = a.getWidth() / 5;
        int h = a.getHeight() / 5;
        return samePixels(a.getSubimage(2 * w, 2 * h, w, h), b.getSubimage(2 * w, 2 * h, w, h));
    }

    private static boolean samePixels(BufferedImage a, BufferedImage b) {
        return difference(a, b) == null;
    }

    /** Null when both pictures are the same, else how they differ (sizes, or how many pixels where). */
    static String difference(BufferedImage a, BufferedImage b) {
        if (a.getWidth() != b.getWidth() || a.getHeight() != b.getHeight()) {
            return "size: " + a.getWidth() + "x" + a.getHeight() + " then " + b.getWidth() + "x" + b.getHeight();
        }
        long differing = 0;
        Rectangle where = null;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                if (a.getRGB(x, y) != b.getRGB(x, y)) {
                    differing++;
                    where = where == null ? new Rectangle(x, y, 1, 1) : where.union(new Rectangle(x, y, 1, 1));
                }
            }
        }
        return where == null ? null : differing + " pixels within (" + where.x + ", " + where.y + ") to ("
                + (where.x + where.width - 1) + ", " + (where.y + where.height - 1) + ") of " + a.getWidth() + "x"
                + a.getHeight();
    }

    static <T> T find(Container root, Class<T> type) {
        for (Component c : root.getComponents()) {
            if (type.isInstance(c)) {
                return type.cast(c);
            }
            if (c instanceof Container inner) {
                T t = find(inner, type);
                if (t != null) {
                    return t;
                }
            }
        }
        return null;
    }

    static void await(String what, BooleanSupplier condition) throws Exception {
        DriverLog.step("waiting for: " + what);
        awaitQuietly(condition, "timed out waiting for: " + what);
        DriverLog.line("ok: " + what);
    }

    private static void awaitQuietly(BooleanSupplier condition, String failure) throws Exception {
        long end = System.currentTimeMillis() + TIMEOUT_MS;
        while (!condition.getAsBoolean()) {
            if (System.currentTimeMillis() > end) {
                throw new AssertionError(failure);
            }
            Thread.sleep(20);
        }
    }

    static void check(String what, boolean condition) {
        if (!condition) {
            throw new AssertionError("failed: " + what);
        }
        DriverLog.line("ok: " + what);
    }
}
