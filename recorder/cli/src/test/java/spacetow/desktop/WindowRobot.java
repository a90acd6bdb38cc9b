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
        robot.mouseMove(p.x + target.getWidth() / 2, p.y + target.getHeight() / 2);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        SwingUtilities.invokeAndWait(() -> {
            frame.toFront();
            target.requestFocusInWindow();
        });
        await("the game has keyboard focus", target::isFocusOwner);
    }

    void press(int key) {
        robot.keyPress(key);
        robot.keyRelease(key);
        robot.waitForIdle();
    }

    void resize(JFrame frame, int width, int height) throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            frame.setSize(width, height);
            frame.validate();
        });
        await("the window is " + width + " × " + height, () -> frame.getSize().equals(new Dimension(width, height)));
        robot.waitForIdle();
    }

    /**
     * The canvas as it is on the screen, once everything asked for has been painted: captured until
     * two captures in a row agree, since the X server may still be showing what was there before
     * (a loaded machine delays the window's pixels reaching the screen).
     */
    void screenshot(GameCanvas canvas, Path file) throws Exception {
        BufferedImage image = stableCapture(canvas);
        ImageIO.write(image, "png", file.toFile());
        System.out.println("screenshot " + file.getFileName() + " " + image.getWidth() + "x" + image.getHeight());
    }

    /** The canvas captured from where the screen shows it ({@link #locate}) until two captures agree. */
    BufferedImage stableCapture(GameCanvas canvas) throws Exception {
        Point at = locate(canvas);
        BufferedImage image = capture(canvas, at);
        for (int tries = 0; tries < 50; tries++) {
            Thread.sleep(100);
            BufferedImage again = capture(canvas, at);
            if (samePixels(image, again)) {
                break;
            }
            image = again;
        }
        return image;
    }

    private BufferedImage capture(GameCanvas canvas, Point at) throws Exception {
        Dimension[] size = new Dimension[1];
        robot.waitForIdle();
        SwingUtilities.invokeAndWait(() -> {
            canvas.paintImmediately(0, 0, canvas.getWidth(), canvas.getHeight());
            java.awt.Toolkit.getDefaultToolkit().sync();
            size[0] = canvas.getSize();
        });
        robot.waitForIdle();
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
        ScreenMarker[] marker = new ScreenMarker[1];
        SwingUtilities.invokeAndWait(() -> marker[0] = ScreenMarker.drawOver(target));
        Rectangle screen = new Rectangle(java.awt.Toolkit.getDefaultToolkit().getScreenSize());
        long end = System.currentTimeMillis() + TIMEOUT_MS;
        Point previous = null;
        Point seen = null;
        while (seen == null || !seen.equals(previous)) {
            if (System.currentTimeMillis() > end) {
                throw new AssertionError("the marker drawn over the window's corner never settled on the screen"
                        + " (last found at " + seen + ")");
            }
            previous = seen;
            Thread.sleep(SETTLE_MS);
            robot.waitForIdle();
            seen = ScreenMarker.find(robot.createScreenCapture(screen), screen.getLocation());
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
            System.out.println("note: the screen shows the window's content at (" + at.x + ", " + at.y
                    + "), AWT reports (" + reported[0].x + ", " + reported[0].y + ")");
        }
        return at;
    }

    /** True when the middle fifth of both pictures (where the camera keeps the ship) is the same. */
    static boolean sameMiddle(BufferedImage a, BufferedImage b) {
        int w = a.getWidth() / 5;
        int h = a.getHeight() / 5;
        return samePixels(a.getSubimage(2 * w, 2 * h, w, h), b.getSubimage(2 * w, 2 * h, w, h));
    }

    private static boolean samePixels(BufferedImage a, BufferedImage b) {
        if (a.getWidth() != b.getWidth() || a.getHeight() != b.getHeight()) {
            return false;
        }
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                if (a.getRGB(x, y) != b.getRGB(x, y)) {
                    return false;
                }
            }
        }
        return true;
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
        awaitQuietly(condition, "timed out waiting for: " + what);
        System.out.println("ok: " + what);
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
        System.out.println("ok: " + what);
    }
}
