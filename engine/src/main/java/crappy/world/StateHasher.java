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
 * {@link StateHash#of}.
 */
final class StateHasher {
    private long[] termById = new long[16];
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
                sum += term - termById[b.id()];
                termById[b.id()] = term;
            }
        }
        return StateHash.combine(updateCount, bodies.size(), sum);
    }

    private void rehashAll(List<Body> bodies) {
        int n = bodies.size();
        if (n > 0 && termById.length <= bodies.get(n - 1).id()) {
            termById = new long[Math.max(bodies.get(n - 1).id() + 1, 2 * termById.length)];
        }
        sum = 0L;
        for (int i = 0; i < n; i++) {
            Body b = bodies.get(i);
            long term = StateHash.term(b);
            termById[b.id()] = term;
            sum += term;
        }
    }
}
