package crappy.world;

import crappy.dynamics.Body;
import crappy.dynamics.Dynamics;
import java.util.Arrays;

/**
 * The bodies one update may have changed, so that the end-of-update work that keeps a copy of
 * every body (the state hash's terms, the snapshot staging) touches only those: the awake simulated
 * bodies, taken just before the sleep stage, which is the last stage to write body state and puts
 * only such bodies to sleep. An asleep body keeps its state until it is woken, which makes it awake
 * again, and a static body never moves; anything else (bodies added, removed or restored, a
 * collision filter or freezing changed) shows as a new {@link Dynamics#bodiesVersion()}, on which
 * each reader rebuilds its copy from every body instead.
 */
final class UpdatedBodies {
    private Body[] bodies = new Body[16];
    private int count;

    /** Remembers the awake simulated bodies of {@code dynamics} (in id order). */
    void collect(Dynamics dynamics) {
        int n = dynamics.movingCount();
        if (bodies.length < n) {
            bodies = new Body[Math.max(n, 2 * bodies.length)];
        }
        for (int i = 0; i < n; i++) {
            bodies[i] = dynamics.moving(i);
        }
        Arrays.fill(bodies, n, Math.max(n, count), null);
        count = n;
    }

    int count() {
        return count;
    }

    /** The body at {@code index} of {@link #count()}, in id order. */
    Body get(int index) {
        return bodies[index];
    }
}
