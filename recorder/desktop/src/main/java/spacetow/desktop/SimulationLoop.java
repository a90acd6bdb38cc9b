package spacetow.desktop;

import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import java.util.function.Supplier;

/**
 * The simulation thread: calls {@code tick} once per period (the world's deltaT of wall time, or a
 * multiple in the viewer) and hands each resulting frame to {@code publish}. The wall clock only
 * paces the calls; it never reaches the simulation, which sees nothing but input frames.
 *
 * <p>Work for the simulation from other threads (seek, step, pause) is queued with {@link #run}
 * and done on this thread between ticks, so the simulation has exactly one thread. When the
 * machine cannot keep up, the loop runs late rather than bursting many updates to catch up: the
 * game slows down instead of jumping.
 *
 * <p>A tick that returns null publishes nothing (nothing changed, so nothing is repainted). Under
 * {@link SteppedClock} the loop ticks only the updates a test grants.
 */
final class SimulationLoop {
    /** How many periods behind the loop may fall before it stops trying to catch up. */
    private static final int MAX_BEHIND = 3;

    private final Supplier<ViewFrame> tick;
    private final Consumer<ViewFrame> publish;
    private final LinkedBlockingQueue<Runnable> work = new LinkedBlockingQueue<>();
    private final Thread thread;
    private volatile long periodNanos;
    private volatile boolean paused;
    private volatile boolean stopped;
    private volatile RuntimeException failure;
    private volatile Runnable onFailure = () -> { };
    /** Null in real time; the test clock otherwise. */
    private final SteppedClock clock = SteppedClock.ifEnabled();

    SimulationLoop(String name, long periodNanos, Supplier<ViewFrame> tick, Consumer<ViewFrame> publish) {
        if (periodNanos < 1) {
            throw new IllegalArgumentException("simulation period must be >= 1 ns but was " + periodNanos);
        }
        this.periodNanos = periodNanos;
        this.tick = tick;
        this.publish = publish;
        this.thread = new Thread(this::loop, name);
        this.thread.setDaemon(true);
    }

    void start() {
        thread.start();
    }

    /** Stops ticking; queued work still runs if already started. Safe to call more than once. */
    void stop() {
        stopped = true;
        work.add(() -> { });
    }

    /** Waits for the thread to end (after {@link #stop}). */
    void join() throws InterruptedException {
        thread.join();
    }

    void setPaused(boolean on) {
        paused = on;
        work.add(() -> { });
    }

    boolean isPaused() {
        return paused;
    }

    /** Called (on the simulation thread) if a tick or queued task throws; the loop has stopped by then. */
    void onFailure(Runnable action) {
        onFailure = action;
    }

    /** What stopped the loop by throwing, or null. */
    RuntimeException failure() {
        return failure;
    }

    void setPeriodNanos(long nanos) {
        periodNanos = Math.max(1, nanos);
    }

    /** Runs {@code task} on the simulation thread before the next tick, then publishes nothing itself. */
    void run(Runnable task) {
        work.add(task);
    }

    private void loop() {
        long next = System.nanoTime();
        try {
            while (!stopped) {
                Runnable task = work.poll(waitNanos(next), TimeUnit.NANOSECONDS);
                if (task != null) {
                    task.run();
                    continue;
                }
                if (paused || stopped) {
                    next = System.nanoTime();
                    if (clock != null) {
                        clock.discard();
                    }
                    continue;
                }
                if (clock != null && !clock.hasPermit()) {
                    continue;
                }
                ViewFrame frame = tick.get();
                if (frame != null) {
                    publish.accept(frame);
                }
                if (clock != null) {
                    clock.completed();
                    continue;
                }
                long period = periodNanos;
                next += period;
                long now = System.nanoTime();
                if (now - next > MAX_BEHIND * period) {
                    next = now;
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (RuntimeException e) {
            // A bug in the game or the frame building: stop cleanly and let the command report it.
            failure = e;
            stopped = true;
            onFailure.run();
        }
    }

    /** How long to wait for queued work before the next tick: until it is due, or a while when paused. */
    private long waitNanos(long next) {
        if (paused) {
            return TimeUnit.MILLISECONDS.toNanos(250);
        }
        if (clock != null) {
            return clock.hasPermit() ? 0 : TimeUnit.MILLISECONDS.toNanos(5);
        }
        return next - System.nanoTime();
    }
}
