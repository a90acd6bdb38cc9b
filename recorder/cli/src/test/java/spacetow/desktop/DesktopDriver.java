package spacetow.desktop;

import java.awt.Component;
import java.awt.Container;
import java.awt.Dimension;
import java.awt.Frame;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.Window;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.WindowEvent;
import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.BooleanSupplier;
import javax.imageio.ImageIO;
import javax.swing.JDialog;
import javax.swing.JFrame;
import javax.swing.SwingUtilities;
import spacetow.cli.Main;

/**
 * Drives the real {@code play} and {@code view} commands on a display with {@link Robot} key
 * presses, in a JVM of its own (started by {@link DesktopTest} with DISPLAY pointing at a virtual X
 * server). Prints one line per check and exits 0 when every check passed.
 *
 * <p>{@code play OUT_DIR}: level 1 recorded to OUT_DIR/play.mcap; thrust and turn; screenshots at
 * three window sizes; the close button pauses and the prompt resumes; Escape then Q quits.
 * {@code view TRACE OUT_DIR}: the trace plays; End, Page Up and Home seek; screenshot; quit.
 */
public final class DesktopDriver {
    private static final long TIMEOUT_MS = 30_000;
    /** Window sizes the play test shoots, all different in shape, so the letterboxing is exercised. */
    static final int[][] SIZES = {{640, 400}, {1024, 576}, {900, 900}};

    private final Robot robot;
    private final Path outDir;

    private DesktopDriver(Path outDir) throws Exception {
        this.robot = new Robot();
        this.robot.setAutoDelay(15);
        this.outDir = outDir;
    }

    public static void main(String[] args) throws Exception {
        try {
            if (args[0].equals("play")) {
                new DesktopDriver(Path.of(args[1])).play();
            } else {
                new DesktopDriver(Path.of(args[2])).view(Path.of(args[1]));
            }
        } catch (Throwable t) {
            System.out.println("FAILED: " + t);
            t.printStackTrace(System.out);
            System.out.flush();
            Runtime.getRuntime().halt(1);
        }
        System.out.flush();
        Runtime.getRuntime().halt(0);
    }

    private void play() throws Exception {
        Path trace = outDir.resolve("play.mcap");
        Command command = Command.start("play", "--level", "1", "--record", trace.toString(), "--mute");
        JFrame frame = awaitFrame(Play.TITLE, command);
        GameCanvas canvas = find(frame, GameCanvas.class);
        focus(frame, canvas);
        long before = update(canvas);
        await("the game updates on its own", () -> update(canvas) > before + 20);
        hold(KeyEvent.VK_UP, 600);
        hold(KeyEvent.VK_LEFT, 250);
        hold(KeyEvent.VK_UP, 300);
        hold(KeyEvent.VK_D, 250);
        await("the ship was unfrozen by the keys", () -> !canvas.latest().shipFrozen());
        check("fuel was used by thrust", canvas.latest().levelFuel() > 0.0);
        for (int[] size : SIZES) {
            resize(frame, size[0], size[1]);
            Path shot = outDir.resolve("play-" + size[0] + "x" + size[1] + ".png");
            screenshot(frame, shot);
            hold(KeyEvent.VK_UP, 200);
        }
        press(KeyEvent.VK_F3);
        robot.delay(300);
        screenshot(frame, outDir.resolve("play-debug.png"));
        press(KeyEvent.VK_F3);

        SwingUtilities.invokeLater(() -> frame.dispatchEvent(new WindowEvent(frame, WindowEvent.WINDOW_CLOSING)));
        JDialog prompt = awaitDialog();
        // An update already running when the game paused may still publish its frame: let it land.
        robot.delay(200);
        long paused = update(canvas);
        robot.delay(400);
        check("closing the window pauses the game", update(canvas) == paused);
        screenshot(prompt, outDir.resolve("play-prompt.png"));
        press(KeyEvent.VK_N);
        await("N resumes the game", () -> update(canvas) > paused + 10);
        check("the window is still open after resuming", frame.isDisplayable());

        focus(frame, canvas);
        press(KeyEvent.VK_ESCAPE);
        awaitDialog();
        press(KeyEvent.VK_Q);
        int code = command.await();
        check("play exits 0 after quitting through the prompt", code == 0);
        check("the recording exists", Files.size(trace) > 0);
        System.out.println("out: " + command.out.toString().trim());
    }

    private void view(Path trace) throws Exception {
        Command command = Command.start("view", trace.toString());
        JFrame frame = awaitFrame(Viewer.TITLE, command);
        GameCanvas canvas = find(frame, GameCanvas.class);
        focus(frame, canvas);
        await("the trace plays", () -> update(canvas) > 30);
        press(KeyEvent.VK_END);
        long length = Long.parseLong(System.getProperty("trace.updates"));
        long lastKeyframe = Long.parseLong(System.getProperty("trace.lastKeyframe"));
        await("End seeks to the last update", () -> update(canvas) == length);
        press(KeyEvent.VK_PAGE_UP);
        await("Page Up seeks back to the last keyframe", () -> update(canvas) == lastKeyframe);
        screenshot(frame, outDir.resolve("view-keyframe.png"));
        check("the status line says the re-simulation matches", canvas.latest().status().contains("matches trace"));
        press(KeyEvent.VK_HOME);
        await("Home seeks to update 1", () -> update(canvas) == 1);
        press(KeyEvent.VK_RIGHT);
        await("Right steps one update", () -> update(canvas) == 2);
        press(KeyEvent.VK_SPACE);
        await("Space plays again", () -> update(canvas) > 10);
        press(KeyEvent.VK_ESCAPE);
        awaitDialog();
        press(KeyEvent.VK_Q);
        check("view exits 0 after quitting through the prompt", command.await() == 0);
    }

    // ---- robot and window utilities ----

    private static long update(GameCanvas canvas) {
        ViewFrame f = canvas.latest();
        return f == null ? -1 : f.update();
    }

    private void focus(JFrame frame, Component target) throws Exception {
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

    private void hold(int key, int millis) {
        robot.keyPress(key);
        robot.delay(millis);
        robot.keyRelease(key);
    }

    private void press(int key) {
        // Not Robot.waitForIdle: the game repaints 50 times a second, so the event queue is never idle for long.
        hold(key, 60);
        robot.delay(100);
    }

    private void resize(JFrame frame, int width, int height) throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            frame.setSize(width, height);
            frame.validate();
        });
        await("the window is " + width + " × " + height, () -> frame.getSize().equals(new Dimension(width, height)));
        robot.delay(400);
    }

    private void screenshot(Window window, Path file) throws Exception {
        Rectangle[] bounds = new Rectangle[1];
        SwingUtilities.invokeAndWait(() -> {
            Container content = window instanceof JFrame f ? f.getContentPane() : ((JDialog) window).getContentPane();
            Point p = content.getLocationOnScreen();
            bounds[0] = new Rectangle(p.x, p.y, content.getWidth(), content.getHeight());
        });
        BufferedImage image = robot.createScreenCapture(bounds[0]);
        ImageIO.write(image, "png", file.toFile());
        System.out.println("screenshot " + file.getFileName() + " " + image.getWidth() + "x" + image.getHeight());
    }

    private static JFrame awaitFrame(String titlePrefix, Command command) throws Exception {
        JFrame[] found = new JFrame[1];
        await("a visible window titled '" + titlePrefix + "'", () -> {
            if (!command.thread.isAlive()) {
                throw new AssertionError("the command ended before opening its window, exit code " + command.code.get()
                        + ": " + command.err);
            }
            for (Frame f : Frame.getFrames()) {
                if (f instanceof JFrame jf && f.isShowing() && f.getTitle() != null && f.getTitle().startsWith(titlePrefix)) {
                    found[0] = jf;
                    return true;
                }
            }
            return false;
        });
        return found[0];
    }

    private static JDialog awaitDialog() throws Exception {
        JDialog[] found = new JDialog[1];
        await("the pause prompt", () -> {
            for (Window w : Window.getWindows()) {
                if (w instanceof JDialog d && d.isShowing() && QuitPrompt.TITLE.equals(d.getTitle()) && d.isFocused()) {
                    found[0] = d;
                    return true;
                }
            }
            return false;
        });
        return found[0];
    }

    private static <T> T find(Container root, Class<T> type) {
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

    private static void await(String what, BooleanSupplier condition) throws Exception {
        long end = System.currentTimeMillis() + TIMEOUT_MS;
        while (!condition.getAsBoolean()) {
            if (System.currentTimeMillis() > end) {
                throw new AssertionError("timed out waiting for: " + what);
            }
            Thread.sleep(20);
        }
        System.out.println("ok: " + what);
    }

    private static void check(String what, boolean condition) {
        if (!condition) {
            throw new AssertionError("failed: " + what);
        }
        System.out.println("ok: " + what);
    }

    /** A CLI command running on a thread of its own, as {@code spacetow ARGS} would run. */
    private static final class Command {
        final StringWriter out = new StringWriter();
        final StringWriter err = new StringWriter();
        final AtomicInteger code = new AtomicInteger(-1);
        Thread thread;

        static Command start(String... args) {
            Command c = new Command();
            c.thread = new Thread(() -> c.code.set(Main.run(new PrintWriter(c.out, true), new PrintWriter(c.err, true), args)),
                    "command");
            c.thread.start();
            return c;
        }

        int await() throws InterruptedException {
            thread.join(TIMEOUT_MS);
            if (thread.isAlive()) {
                throw new AssertionError("the command did not end after quitting");
            }
            if (code.get() != 0) {
                System.out.println("command stderr: " + err);
            }
            return code.get();
        }
    }
}
