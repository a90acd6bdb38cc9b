package spacetow.desktop;

import static spacetow.desktop.WindowRobot.await;
import static spacetow.desktop.WindowRobot.check;
import static spacetow.desktop.WindowRobot.find;

import java.awt.Dimension;
import java.awt.Frame;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import javax.swing.JFrame;
import javax.swing.SwingUtilities;
import spacetow.cli.Main;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;

/**
 * Drives the real {@code play} and {@code view} commands on a display with {@link Robot} key
 * presses, in a JVM of its own (started by {@link DesktopTest} with DISPLAY pointing at a virtual X
 * server). Prints one line per check and exits 0 when every check passed.
 *
 * <p>{@code play OUT_DIR SCRIPT LEVEL_FILE}: under the {@link SteppedClock} (the JVM runs with
 * {@code -Dspacetow.desktop.steppedClock=true}), the title screen offering the shipped levels and
 * LEVEL_FILE's (selected); 1 picks level 1 and Enter starts it, recorded
 * to OUT_DIR/play.mcap; the input script's keys are pressed and released through the Robot and
 * each held for exactly its number of updates; the outcome screen; R restarts (recorded to
 * play-2.mcap); screenshots at three window sizes; Escape pauses without covering the ship; Q
 * quits. Screenshots of the title, the flight and the outcome go to OUT_DIR.
 * {@code view TRACE OUT_DIR}: the trace plays; End, Page Up and Home seek; a click on the
 * timeline seeks; screenshot; quit.
 */
public final class DesktopDriver {
    private static final long TIMEOUT_MS = WindowRobot.TIMEOUT_MS;
    /** Window sizes the play test shoots, all different in shape, so the letterboxing is exercised. */
    static final int[][] SIZES = {{640, 400}, {1024, 576}, {900, 900}};
    /** The window size of the screenshots compared against the stored ones. */
    static final int SHOT_WIDTH = 960;
    static final int SHOT_HEIGHT = 540;
    /** The flight screenshot is taken after this update (towing the payload out). */
    static final long FLIGHT_SHOT_UPDATE = 1300;
    /** The flight logs a line each time it passes a multiple of this many updates. */
    private static final long FLIGHT_LOG_UPDATES = 250;

    private final WindowRobot window;
    private final Robot robot;
    private final Path outDir;

    private DesktopDriver(Path outDir) throws Exception {
        this.window = new WindowRobot();
        this.robot = window.robot();
        this.outDir = outDir;
    }

    public static void main(String[] args) throws Exception {
        DriverLog.watchForStalls();
        try {
            if (args[0].equals("play")) {
                new DesktopDriver(Path.of(args[1])).play(Path.of(args[2]), Path.of(args[3]));
            } else {
                new DesktopDriver(Path.of(args[2])).view(Path.of(args[1]));
            }
        } catch (Throwable t) {
            DriverLog.line("FAILED: " + t);
            t.printStackTrace(System.out);
            System.out.flush();
            Runtime.getRuntime().halt(1);
        }
        System.out.flush();
        Runtime.getRuntime().halt(0);
    }

    private void play(Path script, Path levelFile) throws Exception {
        SteppedClock clock = SteppedClock.ifEnabled();
        check("the window runs on the stepped clock", clock != null);
        Path trace = outDir.resolve("play.mcap");
        Command command = Command.start("play", "--level-file", levelFile.toString(), "--record", trace.toString(),
                "--mute");
        JFrame frame = awaitFrame(Play.TITLE, command);
        GameCanvas canvas = find(frame, GameCanvas.class);
        window.resize(frame, SHOT_WIDTH, SHOT_HEIGHT);
        window.focus(frame, canvas);
        await("the title screen", () -> heading(canvas).equals("SpaceTow"));
        check("the title screen offers the three levels and the level file, which is selected",
                cardText(canvas).contains("Level 3: The Long Way Down") && cardText(canvas).contains("\u25b6 4 My Cave"));
        window.press(KeyEvent.VK_1);
        await("1 picks level 1", () -> cardText(canvas).contains("\u25b6 1 Level 1: The Pit"));
        window.screenshot(canvas, outDir.resolve("title.png"));

        window.press(KeyEvent.VK_ENTER);
        await("Enter starts level 1", () -> canvas.latest() != null && canvas.latest().levelNumber() == 1
                && !(canvas.overlay() instanceof Card c && c.heading().equals("SpaceTow")));
        await("the keys are shown on first play", () -> canvas.overlay() != Overlay.NONE);
        fly(clock, canvas, frame, InputScript.read(script).frames());
        await("the outcome screen", () -> heading(canvas).endsWith("complete!"));
        await("the outcome says the recording is saved", () -> cardText(canvas).contains("recording saved to play.mcap"));
        check("the first completed run is the best", cardText(canvas).contains("new best!"));
        String time = String.format(java.util.Locale.ROOT, "Time %.2f s", canvas.latest().update() * 0.02);
        check("the outcome gives the time (updates × deltaT) and the fuel used",
                cardText(canvas).contains(time) && cardText(canvas).contains("Fuel used "));
        window.screenshot(canvas, outDir.resolve("outcome.png"));

        window.press(KeyEvent.VK_R);
        await("R restarts the level", () -> canvas.overlay() == Overlay.NONE && canvas.latest().update() == 0);
        window.press(KeyEvent.VK_H);
        await("H shows the keys", () -> canvas.overlay() != Overlay.NONE);
        window.press(KeyEvent.VK_F1);
        await("F1 hides them again", () -> canvas.overlay() == Overlay.NONE);
        hold(clock, canvas, KeyEvent.VK_UP, 20);
        advance(clock, canvas, 30);
        check("the restarted attempt flew", canvas.latest().update() == 50 && canvas.latest().levelFuel() > 0.0);
        for (int[] size : SIZES) {
            window.resize(frame, size[0], size[1]);
            window.screenshot(canvas, outDir.resolve("play-" + size[0] + "x" + size[1] + ".png"));
        }
        Dimension windowed = frame.getSize();
        Dimension screen = java.awt.Toolkit.getDefaultToolkit().getScreenSize();
        window.press(KeyEvent.VK_F11);
        await("F11 fills the screen", () -> frame.getSize().equals(screen));
        window.press(KeyEvent.VK_F11);
        await("F11 again gives the window back its size", () -> frame.getSize().equals(windowed));
        DriverLog.line("the window's bounds after fullscreen and back, as AWT has them: " + frame.getBounds());
        window.focus(frame, canvas);
        BufferedImage flying = window.stableCapture(canvas, "the flight before pausing");
        window.press(KeyEvent.VK_ESCAPE);
        await("Escape shows the pause banner", () -> heading(canvas).equals("Paused"));
        check("the pause banner leaves the ship, in the middle of the view, in sight",
                WindowRobot.sameMiddle(flying, window.stableCapture(canvas, "the pause banner")));
        long paused = canvas.latest().update();
        advance(clock, canvas, 25);
        check("the game stands still while paused", canvas.latest().update() == paused);
        window.screenshot(canvas, outDir.resolve("play-paused.png"));
        window.press(KeyEvent.VK_Q);
        int code = command.await();
        check("play exits 0 after Q", code == 0);
        check("the first recording exists", Files.size(trace) > 0);
        check("the restarted attempt has its own recording", Files.size(outDir.resolve("play-2.mcap")) > 0);
        DriverLog.line("out: " + command.out.toString().trim());
    }

    /**
     * Plays {@code frames} through the keyboard: before each run of equal frames, the keys that
     * change are pressed or released, then exactly that many updates run.
     */
    private void fly(SteppedClock clock, GameCanvas canvas, JFrame frame, List<InputFrame> frames) throws Exception {
        InputFrame held = InputFrame.NONE;
        long done = 0;
        boolean shot = false;
        int i = 0;
        int changes = 0;
        long keyNanos = 0;
        long updateNanos = 0;
        while (i < frames.size()) {
            InputFrame want = frames.get(i);
            int run = 1;
            while (i + run < frames.size() && frames.get(i + run).equals(want)) {
                run++;
            }
            long start = System.nanoTime();
            setKeys(held, want);
            held = want;
            awaitHeld(canvas, want);
            long keysArrived = System.nanoTime();
            advance(clock, canvas, run);
            keyNanos += keysArrived - start;
            updateNanos += System.nanoTime() - keysArrived;
            changes++;
            if ((done + run) / FLIGHT_LOG_UPDATES > done / FLIGHT_LOG_UPDATES) {
                DriverLog.line("flying: " + (done + run) + " of " + frames.size() + " updates");
            }
            done += run;
            i += run;
            if (!shot && done >= FLIGHT_SHOT_UPDATE) {
                shot = true;
                check("towing at the flight screenshot", canvas.latest().towing());
                window.screenshot(canvas, outDir.resolve("flight.png"));
            }
        }
        setKeys(held, InputFrame.NONE);
        awaitHeld(canvas, InputFrame.NONE);
        DriverLog.line(String.format(java.util.Locale.ROOT,
                "ok: flew %d updates from the script in %d runs of held keys: %.1f s until the keys arrived, %.1f s"
                        + " running the updates", done, changes, keyNanos / 1e9, updateNanos / 1e9));
    }

    /** Waits until the game's key sampler holds exactly {@code want}: the key events have arrived. */
    private static void awaitHeld(GameCanvas canvas, InputFrame want) throws Exception {
        KeySampler sampler = null;
        for (java.awt.event.KeyListener listener : canvas.getKeyListeners()) {
            if (listener instanceof KeySampler k) {
                sampler = k;
            }
        }
        KeySampler keys = sampler;
        DriverLog.step("waiting for the game to hold the keys " + want);
        long end = System.currentTimeMillis() + TIMEOUT_MS;
        while (!keys.held().equals(want)) {
            if (System.currentTimeMillis() > end) {
                throw new AssertionError("the keys " + want + " never arrived; held " + keys.held());
            }
            Thread.sleep(1);
        }
    }

    /**
     * Presses and releases the keys that change from {@code from} to {@code to}. Their arrival is
     * confirmed by {@link #awaitHeld}, not by {@link Robot#waitForIdle}: that round trip through
     * the event thread and the X server, once for each of the script's 1300 key changes, made the
     * flight take 280 s instead of 40 s when the machine was busy.
     */
    private void setKeys(InputFrame from, InputFrame to) {
        DriverLog.step("pressing and releasing keys for " + to);
        key(KeyEvent.VK_LEFT, from.left(), to.left());
        key(KeyEvent.VK_RIGHT, from.right(), to.right());
        key(KeyEvent.VK_UP, from.thrust(), to.thrust());
        key(KeyEvent.VK_SPACE, from.tow(), to.tow());
        key(KeyEvent.VK_X, from.other(), to.other());
    }

    private void key(int code, boolean was, boolean now) {
        if (now && !was) {
            robot.keyPress(code);
        } else if (was && !now) {
            robot.keyRelease(code);
        }
    }

    /** Holds {@code key} for exactly {@code updates} updates. */
    private void hold(SteppedClock clock, GameCanvas canvas, int key, int updates) throws Exception {
        robot.keyPress(key);
        awaitHeld(canvas, InputFrame.NONE.with(KeySampler.control(key)));
        advance(clock, canvas, updates);
        robot.keyRelease(key);
        awaitHeld(canvas, InputFrame.NONE);
    }

    /** Grants {@code updates} updates and waits until they have run. */
    private static void advance(SteppedClock clock, GameCanvas canvas, long updates) throws Exception {
        DriverLog.step("running " + updates + " updates on the stepped clock from update " + update(canvas));
        clock.advance(updates);
        try {
            clock.awaitDone(TIMEOUT_MS);
        } catch (IllegalStateException e) {
            throw new AssertionError("running " + updates + " updates: " + e.getMessage() + " after "
                    + TIMEOUT_MS / 1000 + " s; the window shows update " + update(canvas), e);
        }
    }

    private static String heading(GameCanvas canvas) {
        return canvas.overlay() instanceof Card card ? card.heading() : "";
    }

    private static String cardText(GameCanvas canvas) {
        if (!(canvas.overlay() instanceof Card card)) {
            return "";
        }
        StringBuilder sb = new StringBuilder();
        for (Card.Row row : card.rows()) {
            sb.append(row.left()).append(' ').append(row.right()).append('\n');
        }
        return sb.toString();
    }

    private void view(Path trace) throws Exception {
        Command command = Command.start("view", trace.toString());
        JFrame frame = awaitFrame(Viewer.TITLE, command);
        GameCanvas canvas = find(frame, GameCanvas.class);
        window.focus(frame, canvas);
        await("the trace plays", () -> update(canvas) > 30);
        window.press(KeyEvent.VK_END);
        long length = Long.parseLong(System.getProperty("trace.updates"));
        long lastKeyframe = Long.parseLong(System.getProperty("trace.lastKeyframe"));
        await("End seeks to the last update", () -> update(canvas) == length);
        window.press(KeyEvent.VK_PAGE_UP);
        await("Page Up seeks back to the last keyframe", () -> update(canvas) == lastKeyframe);
        window.screenshot(canvas, outDir.resolve("view-keyframe.png"));
        check("the viewer shows its timeline", canvas.overlay() instanceof Timeline);
        check("the timeline says the re-simulation matches", ((Timeline) canvas.overlay()).check().equals("matches trace"));
        clickTimeline(canvas, 0.5);
        long middle = 1 + Math.round(0.5 * (length - 1));
        await("a click on the middle of the timeline seeks there", () -> Math.abs(update(canvas) - middle) <= 2);
        window.press(KeyEvent.VK_HOME);
        await("Home seeks to update 1", () -> update(canvas) == 1);
        window.press(KeyEvent.VK_RIGHT);
        await("Right steps one update", () -> update(canvas) == 2);
        window.press(KeyEvent.VK_SPACE);
        await("Space plays again", () -> update(canvas) > 10);
        window.press(KeyEvent.VK_CLOSE_BRACKET);
        await("] doubles the speed", () -> canvas.overlay() instanceof Timeline t && t.speed().equals("2"));
        check("the timeline shows the update and the simulated time",
                canvas.overlay() instanceof Timeline t && t.position() > 0 && t.deltaT() == 0.02);
        window.press(KeyEvent.VK_ESCAPE);
        check("view exits 0 after Escape", command.await() == 0);
    }

    private static long update(GameCanvas canvas) {
        ViewFrame f = canvas.latest();
        return f == null ? -1 : f.update();
    }

    /** Clicks the timeline at {@code fraction} of its length, aimed from where the screen shows the canvas. */
    private void clickTimeline(GameCanvas canvas, double fraction) throws Exception {
        Point p = window.locate(canvas);
        Point[] at = new Point[1];
        SwingUtilities.invokeAndWait(() -> {
            Viewport view = Viewport.fit(canvas.getWidth(), canvas.getHeight());
            Rectangle bar = Timeline.bar(view.width(), view.height());
            at[0] = new Point(p.x + view.x() + bar.x + (int) Math.round(fraction * (bar.width - 1)),
                    p.y + view.y() + bar.y + bar.height / 2);
        });
        robot.mouseMove(at[0].x, at[0].y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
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
            DriverLog.step("waiting for the command to end");
            thread.join(TIMEOUT_MS);
            if (thread.isAlive()) {
                throw new AssertionError("the command did not end in " + TIMEOUT_MS / 1000 + " s after quitting");
            }
            if (code.get() != 0) {
                DriverLog.line("command stderr: " + err);
            }
            return code.get();
        }
    }
}
