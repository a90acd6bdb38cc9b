package spacetow.trace;

import crappy.math.DMath;
import java.util.Arrays;

/**
 * The quaternions of rotations about z that the Foxglove channels write every update,
 * {@code (0, 0, sin(a/2), cos(a/2))}, kept per slot (a body id, a contact point's index) with the
 * bits of what they were computed from, and computed again only when those change. A body's
 * rotation is written twice an update (its entity on {@code /foxglove/scene} and its transform),
 * a body at rest keeps its angle, and a contact against a straight edge keeps its normal: each of
 * these is one computation, not one per message. Since {@link DMath} is deterministic, a value
 * reused for the same bits is the value computing it again would give, so the bytes do not change.
 */
final class Rotations {
    private long[] first = new long[16];
    private long[] second = new long[16];
    private boolean[] known = new boolean[16];
    private double[] z = new double[16];
    private double[] w = new double[16];

    /** Makes {@link #z}, {@link #w} of {@code slot} those of a rotation by {@code angle}. */
    void angle(int slot, double angle) {
        long bits = Double.doubleToRawLongBits(angle);
        if (!holds(slot, bits, 0)) {
            set(slot, bits, 0, angle);
        }
    }

    /** Makes {@link #z}, {@link #w} of {@code slot} those of a rotation turning the x axis to the direction {@code (x, y)}. */
    void direction(int slot, double x, double y) {
        long xBits = Double.doubleToRawLongBits(x);
        long yBits = Double.doubleToRawLongBits(y);
        if (!holds(slot, xBits, yBits)) {
            set(slot, xBits, yBits, DMath.atan2(y, x));
        }
    }

    /** sin of half the angle of {@code slot}'s rotation. */
    double z(int slot) {
        return z[slot];
    }

    /** cos of half the angle of {@code slot}'s rotation. */
    double w(int slot) {
        return w[slot];
    }

    private boolean holds(int slot, long a, long b) {
        if (slot >= known.length) {
            int capacity = Math.max(slot + 1, 2 * known.length);
            first = Arrays.copyOf(first, capacity);
            second = Arrays.copyOf(second, capacity);
            known = Arrays.copyOf(known, capacity);
            z = Arrays.copyOf(z, capacity);
            w = Arrays.copyOf(w, capacity);
            return false;
        }
        return known[slot] && first[slot] == a && second[slot] == b;
    }

    private void set(int slot, long a, long b, double angle) {
        double half = angle * 0.5;
        z[slot] = DMath.sin(half);
        w[slot] = DMath.cos(half);
        first[slot] = a;
        second[slot] = b;
        known[slot] = true;
    }
}
