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

    private final Robot robot;

    WindowRobot() throws Exception {
        this.robot = new Robot();
        this.robot.setAutoDelay(0);
    }

    Robot robot() {
        return robot;
    }

    void focus(JFrame frame, Component target) throws Exception {
        Point p = target.getLocationOnScreen();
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

    BufferedImage stableCapture(GameCanvas canvas) throws Exception {
        BufferedImage image = capture(canvas);
        for (int tries = 0; tries < 50; tries++) {
            Thread.sleep(100);
            BufferedImage again = capture(canvas);
            if (samePixels(image, again)) {
                break;
            }
            image = again;
        }
        return image;
    }

    BufferedImage capture(GameCanvas canvas) throws Exception {
        Rectangle[] bounds = new Rectangle[1];
        robot.waitForIdle();
        SwingUtilities.invokeAndWait(() -> {
            canvas.paintImmediately(0, 0, canvas.getWidth(), canvas.getHeight());
            java.awt.Toolkit.getDefaultToolkit().sync();
            Point p = canvas.getLocationOnScreen();
            bounds[0] = new Rectangle(p.x, p.y, canvas.getWidth(), canvas.getHeight());
        });
        robot.waitForIdle();
        return robot.createScreenCapture(bounds[0]);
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
        long end = System.currentTimeMillis() + TIMEOUT_MS;
        while (!condition.getAsBoolean()) {
            if (System.currentTimeMillis() > end) {
                throw new AssertionError("timed out waiting for: " + what);
            }
            Thread.sleep(20);
        }
        System.out.println("ok: " + what);
    }

    static void check(String what, boolean condition) {
        if (!condition) {
            throw new AssertionError("failed: " + what);
        }
        System.out.println("ok: " + what);
    }
}
