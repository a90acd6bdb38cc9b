package spacetow.desktop;

import java.util.Comparator;
import java.util.Locale;
import java.util.Map;

/**
 * The window drivers' log: one line per step, each prefixed by the seconds since the driver
 * started and the seconds the step took (since the line before), so a slow step stands out in
 * {@code play-driver.log} and {@code view-driver.log}.
 *
 * <p>It also watches for a stalled driver: every wait of the driver has its own deadline and
 * fails with a line of its own, but a call into AWT can block with none (a task for a busy event
 * thread, a robot waiting for it). When a step has run for {@link #STALL_MS} with no line logged,
 * the log names it, prints every thread's stack and ends the JVM with exit code 1, long before
 * the test's limit for the whole child JVM.
 */
final class DriverLog {
    /** Longer than any single wait of the driver ({@link WindowRobot#TIMEOUT_MS}), well under the test's limit. */
    static final long STALL_MS = WindowRobot.TIMEOUT_MS + 15_000;
    private static final long START = System.nanoTime();
    private static long previous = START;
    private static String underWay = "starting";
    private static long underWaySince = START;

    private DriverLog() {
    }

    /** Prints {@code text} with the elapsed and step times. */
    static synchronized void line(String text) {
        long now = System.nanoTime();
        System.out.println(String.format(Locale.ROOT, "%7.2f s %+7.2f s  %s", seconds(now - START),
                seconds(now - previous), text));
        previous = now;
    }

    /** Names the step now under way, for the stall report (not logged), and starts its stall clock. */
    static synchronized void step(String what) {
        underWay = what;
        underWaySince = System.nanoTime();
    }

    /** Starts the stall watch on a daemon thread. */
    static void watchForStalls() {
        Thread watch = new Thread(() -> {
            try {
                while (true) {
                    Thread.sleep(250);
                    checkStalled();
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, "driver-stall-watch");
        watch.setDaemon(true);
        watch.start();
    }

    private static synchronized void checkStalled() {
        long quiet = (System.nanoTime() - Math.max(previous, underWaySince)) / 1_000_000;
        if (quiet < STALL_MS) {
            return;
        }
        line("FAILED: stalled for " + quiet / 1000 + " s, during: " + underWay + "; the threads:");
        Map<Thread, StackTraceElement[]> stacks = Thread.getAllStackTraces();
        stacks.keySet().stream().sorted(Comparator.comparing(Thread::getName)).forEach(t -> {
            System.out.println("\"" + t.getName() + "\" " + t.getState());
            for (StackTraceElement frame : stacks.get(t)) {
                System.out.println("    at " + frame);
            }
        });
        System.out.flush();
        Runtime.getRuntime().halt(1);
    }

    private static double seconds(long nanos) {
        return nanos / 1e9;
    }
}
