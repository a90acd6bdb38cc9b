package spacetow.bench;

import com.sun.management.ThreadMXBean;
import java.io.PrintWriter;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryMXBean;
import java.util.List;
import java.util.Locale;
import java.util.function.LongConsumer;
import spacetow.game.GameEvent;
import spacetow.game.GameSession;
import spacetow.input.InputFrame;
import spacetow.level.DebrisDef;
import spacetow.level.LevelCatalog;
import spacetow.level.LevelDef;

/**
 * Long play: a session of the shipped level 1 in which the ship crashes every {@code crashEvery}
 * simulated seconds for {@code minutes} simulated minutes. A key press respawns the ship, the next
 * releases it, and it falls onto the ledge below its start about 3.4 s later, leaving six pieces of
 * debris each time. Every {@code reportEvery} simulated minutes it prints the thread-CPU and
 * wall-clock nanoseconds per update over that stretch, the bodies and debris pieces in the world,
 * and the heap in use after a full collection (taken outside the timed updates), so that a cost or
 * memory growing with the length of play shows. The level's debris bound and lifetime can be
 * replaced, e.g. the bound by {@link DebrisDef#LARGEST_MAX_PIECES} and the lifetime by
 * {@link DebrisDef#LONGEST_LIFETIME} to see play that keeps (nearly) all its debris.
 *
 * <p>Run: {@code ./spacetow bench long-play [--minutes M] [--crash-every S] [--report-every M]
 * [--max-debris N] [--debris-lifetime S]}. It lives beside the other benchmarks, outside the game, because it reads the clock.
 */
public final class LongPlayBenchmark {
    /** Updates after a respawn before the ship is released: a fresh key press, the previous frame empty. */
    private static final int RELEASE_AFTER = 2;
    /** Progress is told every 1024 updates: often enough for a display, rare enough to cost nothing. */
    private static final long PROGRESS_MASK = 1023;

    private LongPlayBenchmark() {
    }

    /**
     * The settings of one run; {@code maxDebris} below 0 keeps the level's own bound, a
     * {@code debrisLifetime} of NaN its own lifetime.
     */
    public record Settings(double minutes, double crashEverySeconds, double reportEveryMinutes, int maxDebris,
            double debrisLifetime) {
        /** Shipped level 1 with the debris rules these settings give. */
        public LevelDef level() {
            LevelDef level = LevelCatalog.shipped().level(0);
            DebrisDef own = level.debris();
            return level.withDebris(new DebrisDef(maxDebris >= 0 ? maxDebris : own.maxPieces(),
                    Double.isNaN(debrisLifetime) ? own.lifetime() : debrisLifetime));
        }

        /** Updates between crashes. */
        public int period() {
            return (int) Math.round(crashEverySeconds / deltaT());
        }

        /** Updates of the whole run. */
        public long updates() {
            return Math.round(minutes * 60.0 / deltaT());
        }

        private double deltaT() {
            return LevelCatalog.shipped().level(0).scene().world().deltaT();
        }
    }

    /** As {@link #report(PrintWriter, Settings, LongConsumer)} without progress. */
    public static long report(PrintWriter out, Settings settings) {
        return report(out, settings, done -> {
        });
    }

    /**
     * Runs the session and prints its table; {@code progress} hears the updates done now and then
     * (display only). Returns the final state hash.
     */
    public static long report(PrintWriter out, Settings settings, LongConsumer progress) {
        LevelDef level = settings.level();
        double deltaT = level.scene().world().deltaT();
        int period = settings.period();
        int window = (int) Math.round(settings.reportEveryMinutes() * 60.0 / deltaT);
        long total = settings.updates();
        GameSession game = new GameSession(List.of(level), 0, 1L);
        out.printf(Locale.ROOT, "long play: %s, %.0f updates/s, a crash every %.1f s (%d updates), %.1f simulated minutes,"
                + " debris bound %d pieces, lifetime %.1f s%n", level.id(), 1.0 / deltaT, settings.crashEverySeconds(),
                period, settings.minutes(), level.debris().maxPieces(), level.debris().lifetime());
        out.printf(Locale.ROOT, "%9s %9s %8s %12s %12s %7s %7s %10s%n", "sim min", "updates", "crashes", "cpu ns/upd",
                "wall ns/upd", "bodies", "debris", "heap MiB");
        out.flush();
        ThreadMXBean threads = (ThreadMXBean) ManagementFactory.getThreadMXBean();
        MemoryMXBean memory = ManagementFactory.getMemoryMXBean();
        long crashes = 0;
        for (long done = 0; done < total; ) {
            long stretch = Math.min(window, total - done);
            long cpuStart = threads.getCurrentThreadCpuTime();
            long start = System.nanoTime(); // determinism-exempt: benchmark timing, outside the simulation
            for (long i = 0; i < stretch; i++, done++) {
                crashes += crashesIn(game.step(frame(done, period)));
                if ((done & PROGRESS_MASK) == 0) {
                    progress.accept(done);
                }
            }
            long wall = System.nanoTime() - start; // determinism-exempt: benchmark timing
            long cpu = threads.getCurrentThreadCpuTime() - cpuStart;
            System.gc();
            double heapMiB = memory.getHeapMemoryUsage().getUsed() / (1024.0 * 1024.0);
            out.printf(Locale.ROOT, "%9.1f %9d %8d %12.0f %12.0f %7d %7d %10.1f%n", done * deltaT / 60.0, done, crashes,
                    (double) cpu / stretch, (double) wall / stretch, game.snapshot().bodies().size(),
                    game.captureSession().debrisIds().size(), heapMiB);
            out.flush();
        }
        out.printf(Locale.ROOT, "final state hash %016x%n", game.stateHash());
        out.flush();
        return game.stateHash();
    }

    /**
     * The same play as an input script (docs/input-format.md), so that it can be recorded as a
     * trace: per period, the respawn key (left), one empty update, the release key, then nothing.
     */
    public static String script(Settings settings) {
        int period = settings.period();
        long total = settings.updates();
        StringBuilder sb = new StringBuilder("# long play: a crash every " + period + " updates\n");
        for (long start = 0; start < total; start += period) {
            long rest = Math.min(period, total - start);
            for (long u = 0; u < rest; u++) {
                boolean key = frame(start + u, period).anyKey();
                long run = 1;
                while (u + run < rest && frame(start + u + run, period).anyKey() == key) {
                    run++;
                }
                sb.append(run).append(key ? " left\n" : " none\n");
                u += run - 1;
            }
        }
        return sb.toString();
    }

    /** A key pressed at the start of every period (the respawn) and {@link #RELEASE_AFTER} updates later (the release). */
    static InputFrame frame(long update, int period) {
        long phase = update % period;
        return phase == 0 || phase == RELEASE_AFTER ? new InputFrame(true, false, false, false, false) : InputFrame.NONE;
    }

    private static int crashesIn(List<GameEvent> events) {
        int n = 0;
        for (GameEvent event : events) {
            if (event instanceof GameEvent.Crash) {
                n++;
            }
        }
        return n;
    }
}
