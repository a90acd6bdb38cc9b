package crappy.collision;

import java.util.Arrays;

/**
 * Candidate pairs as packed longs {@code (lowId << 32) | highId}. Sorting the packed values puts
 * pairs in id order (by lower id, then higher id); deterministic because primitive sorting has a
 * unique result. Reused between iterations, so steady state allocates nothing.
 */
public final class PairBuffer {
    private long[] pairs = new long[64];
    private int size;

    public void clear() {
        size = 0;
    }

    /** Adds the unordered pair {a, b}; a and b must differ and be >= 0. */
    public void add(int a, int b) {
        if (size == pairs.length) {
            pairs = Arrays.copyOf(pairs, size * 2);
        }
        pairs[size++] = a < b ? pack(a, b) : pack(b, a);
    }

    static long pack(int low, int high) {
        return ((long) low << 32) | (high & 0xffffffffL);
    }

    /** Sorts into id order and drops duplicates. */
    public void sortUnique() {
        Arrays.sort(pairs, 0, size);
        int out = 0;
        for (int i = 0; i < size; i++) {
            if (out == 0 || pairs[out - 1] != pairs[i]) {
                pairs[out++] = pairs[i];
            }
        }
        size = out;
    }

    public int size() {
        return size;
    }

    public int lowId(int i) {
        return (int) (pairs[i] >>> 32);
    }

    public int highId(int i) {
        return (int) pairs[i];
    }

    long packed(int i) {
        return pairs[i];
    }
}
