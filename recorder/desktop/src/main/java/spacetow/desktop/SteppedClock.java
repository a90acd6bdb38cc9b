package spacetow.desktop;

/**
 * A clock for tests of the real window: with the system property {@value #PROPERTY} set to
 * {@code true}, the game and viewer loops do not tick on the wall clock but only as many updates
 * as {@link #advance} grants, so a test can hold a key for exactly N updates. The simulation sees
 * nothing of this: it is only pacing.
 */
final class SteppedClock {
    static final String PROPERTY = "spacetow.desktop.steppedClock";
    private static final SteppedClock SHARED = new SteppedClock();

    private long granted;
    private long completed;

    private SteppedClock() {
    }

    /** The shared clock when the property is set, else null (real time). */
    static SteppedClock ifEnabled() {
        return Boolean.getBoolean(PROPERTY) ? SHARED : null;
    }

    /** Lets the loop run {@code updates} more updates. */
    synchronized void advance(long updates) {
        granted += updates;
        notifyAll();
    }

    /** Waits until every granted update has run (or was dropped because the loop paused). */
    synchronized void awaitDone(long timeoutMillis) throws InterruptedException {
        long end = System.currentTimeMillis() + timeoutMillis;
        while (completed < granted) {
            long left = end - System.currentTimeMillis();
            if (left <= 0) {
                throw new IllegalStateException("stepped clock: " + (granted - completed) + " updates still to run");
            }
            wait(left);
        }
    }

    synchronized boolean hasPermit() {
        return completed < granted;
    }

    /** Called by the loop after each tick. */
    synchronized void completed() {
        completed++;
        notifyAll();
    }

    /** Called by a paused loop: updates granted while paused are dropped, not saved up. */
    synchronized void discard() {
        completed = granted;
        notifyAll();
    }
}
