package crappy.world;

import crappy.dynamics.Body;
import crappy.dynamics.Dynamics;
import crappy.dynamics.Joint;
import java.util.List;

/**
 * Keeps {@link StateHash} up to date incrementally: the sum of the bodies' terms is kept between
 * updates, and an update re-hashes only the bodies it may have changed ({@link UpdatedBodies}),
 * replacing each one's old term by its new one. An update in which every body is asleep therefore
 * hashes no body at all. Whenever the body list changed ({@link Dynamics#bodiesVersion()}) every
 * term is computed afresh. Sums mod 2⁶⁴ are exact, so the result is bit-identical to
 * {@link StateHash#of}. The terms are kept by the bodies' {@link Body#index() index}, which holds
 * while the body list is unchanged, so that they are bounded by the bodies in the world.
 */
final class StateHasher {
    private long[] termByIndex = new long[16];
    private long sum;
    private long seenVersion = -1;

    /** The same value as {@link StateHash#of}{@code (updateCount, dynamics.bodies(), joints)}. */
    long hash(long updateCount, Dynamics dynamics, UpdatedBodies updated, List<Joint> joints) {
        return StateHash.mixJoints(hash(updateCount, dynamics, updated), joints);
    }

    /** The same value as {@link StateHash#of}{@code (updateCount, dynamics.bodies())}. */
    long hash(long updateCount, Dynamics dynamics, UpdatedBodies updated) {
        List<Body> bodies = dynamics.bodies();
        if (dynamics.bodiesVersion() != seenVersion) {
            rehashAll(bodies);
            seenVersion = dynamics.bodiesVersion();
        } else {
            for (int i = 0, n = updated.count(); i < n; i++) {
                Body b = updated.get(i);
                long term = StateHash.term(b);
                sum += term - termByIndex[b.index()];
                termByIndex[b.index()] = term;
            }
        }
        return StateHash.combine(updateCount, bodies.size(), sum);
    }

    /** How many bodies the kept terms have room for. */
    int capacity() {
        return termByIndex.length;
    }

    private void rehashAll(List<Body> bodies) {
        int n = bodies.size();
        if (termByIndex.length < n) {
            termByIndex = new long[Math.max(n, 2 * termByIndex.length)];
        }
        sum = 0L;
        for (int i = 0; i < n; i++) {
            long term = StateHash.term(bodies.get(i));
            termByIndex[i] = term;
            sum += term;
        }
    }
}
