package spacetow.desktop;

import java.awt.Frame;
import java.awt.Robot;
import java.awt.event.KeyEvent;
import java.lang.management.ManagementFactory;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.function.BooleanSupplier;
import javax.swing.JFrame;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;
import spacetow.trace.Trace;
import spacetow.trace.TraceReader;

/**
 * What the window costs when nothing happens, and how evenly it paints when something does: the
 * CPU used by this whole JVM (every thread: simulation, painting, the trace writer, the JIT and GC)
 * as a percentage of one core over {@code SECONDS} of wall time, for a paused viewer, the play
 * window at its title screen, with a level started and waiting for its first key, and paused; then
 * the paint-to-paint interval and the paint time while level 1 is flown (and recorded) from its
 * fixture script on the real clock for {@code SECONDS}, and how long quitting takes to complete the
 * recording. Run by {@code scripts/desktop-bench.sh}, which
 * provides the display; prints one line per figure.
 *
 * <p>Usage: {@code DesktopIdleBench TRACE SCRIPT [SECONDS]}, or {@code DesktopIdleBench --flight-only
 * SCRIPT SECONDS} for the flight and quitting alone (run by {@code scripts/desktop-quit-bench.sh}
 * after a long flight).
 */
public final class DesktopIdleBench {
    private static final com.sun.management.OperatingSystemMXBean OS =
            (com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean();

    private final Robot robot;
    private final long seconds;

    private DesktopIdleBench(long seconds) throws Exception {
        this.robot = new Robot();
        this.seconds = seconds;
    }

    public static void main(String[] args) throws Exception {
        // TRACE SCRIPT [SECONDS], or --flight-only SCRIPT SECONDS: the script and seconds are the last two.
        boolean flightOnly = args[0].equals("--flight-only");
        Path script = Path.of(args[1]);
        long seconds = args.length > 2 ? Long.parseLong(args[2]) : 30;
        DesktopIdleBench bench = new DesktopIdleBench(seconds);
        try {
            if (!flightOnly) {
                bench.viewer(TraceReader.read(Path.of(args[0])));
            }
            bench.play(InputScript.read(script).frames(), !flightOnly);
        } catch (Exception | AssertionError e) {
            System.out.println("desktop-bench: FAILED: " + e);
            e.printStackTrace(System.out);
        } finally {
            System.out.flush();
            Runtime.getRuntime().halt(0);
        }
    }

    private void viewer(Trace trace) throws Exception {
        Thread viewer = new Thread(() -> {
            try {
                Viewer.run(TraceWindows.whole(trace), "bench");
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, "viewer");
        viewer.start();
        GameCanvas canvas = canvasOf(Viewer.TITLE);
        await(() -> canvas.latest() != null && canvas.latest().update() > 20);
        press(KeyEvent.VK_SPACE);
        cpu("viewer, paused", canvas);
        press(KeyEvent.VK_ESCAPE);
        viewer.join(10_000);
    }

    /** The play window: idle figures when {@code idle}, then the scripted flight and quitting. */
    private void play(List<InputFrame> script, boolean idle) throws Exception {
        Path recording = java.nio.file.Files.createTempDirectory("desktop-bench").resolve("bench.mcap");
        Thread play = new Thread(() -> {
            try {
                Play.run(Attempts.recordedTo(recording, 0), 1, true);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, "play");
        play.start();
        GameCanvas canvas = canvasOf(Play.TITLE);
        if (idle) {
            cpu("play, title screen", canvas);
        }
        press(KeyEvent.VK_ENTER);
        // The level waits for the first key that flies: the HUD is on, no update has run.
        await(() -> canvas.options().hud());
        if (idle) {
            cpu("play, level waiting for its first key", canvas);
            press(KeyEvent.VK_ESCAPE);
            cpu("play, paused", canvas);
            press(KeyEvent.VK_ESCAPE);
        }
        frames(canvas, script);
        press(KeyEvent.VK_ESCAPE);
        robot.keyPress(KeyEvent.VK_Q);
        robot.keyRelease(KeyEvent.VK_Q);
        long quit = System.nanoTime();
        play.join(30_000);
        double millis = (System.nanoTime() - quit) / 1e6;
        System.out.printf(Locale.ROOT, "quit (Q to the window closed, recording of %d updates complete): %.0f ms, %d bytes%n",
                TraceReader.read(recording).updates(), millis, java.nio.file.Files.size(recording));
    }

    /** CPU of this JVM over the measuring time, after a settling second, with the repaints asked for. */
    private void cpu(String what, GameCanvas canvas) throws Exception {
        Thread.sleep(2000);
        long repaints = canvas.repaintsRequested();
        long cpu = OS.getProcessCpuTime();
        long wall = System.nanoTime();
        Thread.sleep(seconds * 1000);
        double percent = 100.0 * (OS.getProcessCpuTime() - cpu) / (System.nanoTime() - wall);
        System.out.printf(Locale.ROOT, "%-34s cpu %5.2f %% of a core over %d s, %d repaints%n", what + ":", percent,
                seconds, canvas.repaintsRequested() - repaints);
    }

    /** Flies the script on the real clock and reports paint intervals and paint times. */
    private void frames(GameCanvas canvas, List<InputFrame> script) throws Exception {
        List<long[]> paints = new ArrayList<>();
        canvas.onPainted((start, end) -> {
            synchronized (paints) {
                paints.add(new long[] {start, end});
            }
        });
        long first = canvas.latest().update();
        long end = System.nanoTime() + seconds * 1_000_000_000L;
        InputFrame held = InputFrame.NONE;
        while (System.nanoTime() < end) {
            int index = (int) (canvas.latest().update() - first);
            InputFrame want = index < script.size() ? script.get(index) : InputFrame.NONE;
            setKeys(held, want);
            held = want;
            Thread.sleep(2);
        }
        setKeys(held, InputFrame.NONE);
        canvas.onPainted(null);
        long[] intervals;
        long[] durations;
        synchronized (paints) {
            intervals = new long[Math.max(0, paints.size() - 1)];
            durations = new long[paints.size()];
            for (int i = 0; i < paints.size(); i++) {
                durations[i] = paints.get(i)[1] - paints.get(i)[0];
                if (i > 0) {
                    intervals[i - 1] = paints.get(i)[0] - paints.get(i - 1)[0];
                }
            }
        }
        System.out.printf(Locale.ROOT, "scripted flight, %d s: %d updates, %d paints%n", seconds,
                canvas.latest().update() - first, durations.length);
        System.out.println("  frame interval (paint to paint): " + percentiles(intervals));
        System.out.println("  paint time:                      " + percentiles(durations));
    }

    private static String percentiles(long[] nanos) {
        if (nanos.length == 0) {
            return "no frames";
        }
        long[] sorted = nanos.clone();
        Arrays.sort(sorted);
        return String.format(Locale.ROOT, "p50 %.2f ms  p99 %.2f ms  max %.2f ms", ms(sorted, 0.50), ms(sorted, 0.99),
                sorted[sorted.length - 1] / 1e6);
    }

    private static double ms(long[] sorted, double q) {
        return sorted[Math.min(sorted.length - 1, (int) Math.floor(q * sorted.length))] / 1e6;
    }

    private void setKeys(InputFrame from, InputFrame to) {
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

    private void press(int code) throws InterruptedException {
        robot.keyPress(code);
        robot.keyRelease(code);
        Thread.sleep(300);
    }

    private static GameCanvas canvasOf(String titlePrefix) throws Exception {
        GameCanvas[] found = new GameCanvas[1];
        await(() -> {
            for (Frame f : Frame.getFrames()) {
                if (f instanceof JFrame jf && f.isShowing() && f.getTitle().startsWith(titlePrefix)) {
                    for (java.awt.Component c : jf.getContentPane().getComponents()) {
                        if (c instanceof GameCanvas canvas && canvas.isFocusOwner()) {
                            found[0] = canvas;
                            return true;
                        }
                    }
                }
            }
            return false;
        });
        return found[0];
    }

    private static void await(BooleanSupplier condition) throws InterruptedException {
        long end = System.currentTimeMillis() + 30_000;
        while (!condition.getAsBoolean()) {
            if (System.currentTimeMillis() > end) {
                throw new IllegalStateException("timed out waiting for the window");
            }
            Thread.sleep(20);
        }
    }
}
