package crappy.world;

import crappy.dynamics.Body;
import crappy.dynamics.BodyType;
import crappy.dynamics.Joint;
import java.util.List;

/**
 * Computes exactly {@link StateHash#of} but skips the byte-by-byte work for runs of consecutive
 * static bodies, whose bytes never change (a static body cannot be moved or given a velocity).
 *
 * <p>Why a run can be skipped: one FNV-1a step is h' = (h XOR b)·P (mod 2⁶⁴), and because b < 256,
 * h XOR b = h + δ with δ = ((h mod 256) XOR b) − (h mod 256), which depends on h's low byte only;
 * that low byte evolves on its own (l' = (l XOR b)·P mod 256). So over a fixed byte sequence of
 * length m, h_m = P^m·h_0 + C(l_0), where C depends only on the low byte l_0 of the starting hash.
 * For each run this class tabulates C for all 256 low bytes once (by hashing the run from h_0 =
 * l_0, which gives C(l_0) = h_m − P^m·l_0), then hashes the whole run with one multiply and add.
 * Arithmetic mod 2⁶⁴ is exact, so the result is bit-identical to the plain loop.
 *
 * <p>The table of a run is kept while the run holds the same body objects in the same order; any
 * change (a static body added or removed) rebuilds it.
 */
final class StateHasher {
    /** Runs shorter than this are hashed directly: tabulating them would not pay for itself. */
    static final int MIN_RUN = 8;
    private Run[] runs = new Run[4];
    private int runCount;

    /** The same value as {@link StateHash#of}{@code (updateCount, bodies, joints)}. */
    long hash(long updateCount, List<Body> bodies, List<Joint> joints) {
        return StateHash.mixJoints(hash(updateCount, bodies), joints);
    }

    /** The same value as {@link StateHash#of}{@code (updateCount, bodies)}. */
    long hash(long updateCount, List<Body> bodies) {
        long h = StateHash.mix(StateHash.OFFSET_BASIS, updateCount);
        int n = bodies.size();
        h = StateHash.mix(h, (long) n);
        int used = 0;
        int i = 0;
        while (i < n) {
            int end = staticRunEnd(bodies, i);
            if (end - i >= MIN_RUN) {
                Run run = runFor(used++, bodies, i, end);
                h = run.multiplier * h + run.constant[(int) (h & 0xff)];
                i = end;
            } else {
                h = mixBody(h, bodies.get(i));
                i++;
            }
        }
        runCount = used;
        return h;
    }

    private static int staticRunEnd(List<Body> bodies, int from) {
        int end = from;
        while (end < bodies.size() && bodies.get(end).type() == BodyType.STATIC) {
            end++;
        }
        return end;
    }

    /** The cached run at {@code slot} when it holds exactly bodies[from, to); otherwise a new one. */
    private Run runFor(int slot, List<Body> bodies, int from, int to) {
        if (slot < runCount && runs[slot].matches(bodies, from, to)) {
            return runs[slot];
        }
        if (slot == runs.length) {
            runs = java.util.Arrays.copyOf(runs, 2 * runs.length);
        }
        Run run = new Run(bodies, from, to);
        runs[slot] = run;
        runCount = Math.max(runCount, slot + 1);
        return run;
    }

    /** One body's bytes, exactly as {@link StateHash#of} feeds them. */
    static long mixBody(long hash, Body b) {
        long h = StateHash.mix(hash, (long) b.id());
        h = StateHash.mix(h, b.positionX());
        h = StateHash.mix(h, b.positionY());
        h = StateHash.mix(h, b.angle());
        h = StateHash.mix(h, b.velocityX());
        h = StateHash.mix(h, b.velocityY());
        h = StateHash.mix(h, b.angularVelocity());
        return StateHash.mixSleep(h, b);
    }

    /** A tabulated run of static bodies: h_out = multiplier · h_in + constant[h_in mod 256]. */
    private static final class Run {
        final Body[] bodies;
        final long multiplier;
        final long[] constant = new long[256];

        Run(List<Body> source, int from, int to) {
            bodies = source.subList(from, to).toArray(new Body[0]);
            long m = 1;
            for (int k = 0; k < 8 * 7 * bodies.length; k++) {
                m *= StateHash.PRIME;
            }
            multiplier = m;
            for (int low = 0; low < 256; low++) {
                long h = low;
                for (Body b : bodies) {
                    h = mixBody(h, b);
                }
                constant[low] = h - m * low;
            }
        }

        boolean matches(List<Body> source, int from, int to) {
            if (to - from != bodies.length) {
                return false;
            }
            for (int k = 0; k < bodies.length; k++) {
                if (source.get(from + k) != bodies[k]) {
                    return false;
                }
            }
            return true;
        }
    }
}
