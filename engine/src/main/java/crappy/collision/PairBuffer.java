package crappy.collision;

import java.util.Arrays;

/**
 * Candidate pairs as packed longs {@code (lowId << 32) | highId}. Sorting the packed values puts
 * pairs in id order (by lower id, then higher id); deterministic because primitive sorting has a
 * unique result. Reused between iterations, so steady state allocates nothing.
 */
public final class PairBuffer {
    /** Buckets up to this size are insertion-sorted; larger ones (a ground under many bodies) use the library sort. */
    private static final int SMALL_BUCKET = 32;

    private long[] pairs = new long[64];
    private int size;
    /** Scratch for {@link #bucketSort}: the sorted pairs, swapped with {@link #pairs} afterwards. */
    private long[] sorted = new long[64];
    private int[] bucketStart = new int[0];

    public void clear() {
        size = 0;
    }

    /** Adds the unordered pair {a, b}; a and b must differ and be >= 0. */
    public void add(int a, int b) {
        if (size == pairs.length) {
            pairs = Arrays.copyOf(pairs, size * 2);
        }
        // min and max rather than a comparison: the broad phase meets ids in x order, not id order,
        // so a branch on which is lower would be mispredicted about every other pair
        pairs[size++] = pack(Math.min(a, b), Math.max(a, b));
    }

    /** Makes room for {@code capacity} pairs, so that {@link #addPackedIf} may be called that often. */
    void reserve(int capacity) {
        if (capacity > pairs.length) {
            pairs = Arrays.copyOf(pairs, Math.max(capacity, 2 * pairs.length));
        }
    }

    /**
     * Appends an already packed pair when {@code keep}, without a branch (the slot is written
     * either way and counted only when kept); the caller has {@link #reserve reserved} the room and
     * appends in order, so no {@link #sortUnique} is needed.
     */
    void addPackedIf(long pair, boolean keep) {
        pairs[size] = pair;
        size += keep ? 1 : 0;
    }

    static long pack(int low, int high) {
        return ((long) low << 32) | (high & 0xffffffffL);
    }

    /**
     * Sorts into id order and drops duplicates. Pairs come from bodies with small, dense ids, so
     * they are first bucketed by lower id (a counting sort, linear) and each bucket, a body's few
     * higher-id neighbours, is then sorted on its own. The sorted order of distinct longs is
     * unique, so this is the same result as one comparison sort of the whole buffer, only cheaper.
     * Sparse ids (many more ids than pairs) use the comparison sort directly.
     */
    public void sortUnique() {
        int maxLow = -1;
        for (int i = 0; i < size; i++) {
            maxLow = Math.max(maxLow, (int) (pairs[i] >>> 32));
        }
        if (size < 2 * SMALL_BUCKET || maxLow >= 4 * size) {
            Arrays.sort(pairs, 0, size);
        } else {
            bucketSort(maxLow);
        }
        int out = 0;
        for (int i = 0; i < size; i++) {
            if (out == 0 || pairs[out - 1] != pairs[i]) {
                pairs[out++] = pairs[i];
            }
        }
        size = out;
    }

    /** Counting sort by lower id into {@link #sorted}, then each bucket sorted by higher id; swaps the arrays. */
    private void bucketSort(int maxLow) {
        if (bucketStart.length < maxLow + 2) {
            bucketStart = new int[Math.max(maxLow + 2, 2 * bucketStart.length)];
        }
        if (sorted.length < size) {
            sorted = new long[pairs.length];
        }
        Arrays.fill(bucketStart, 0, maxLow + 2, 0);
        for (int i = 0; i < size; i++) {
            bucketStart[(int) (pairs[i] >>> 32) + 1]++;
        }
        for (int b = 0; b <= maxLow; b++) {
            bucketStart[b + 1] += bucketStart[b];
        }
        for (int i = 0; i < size; i++) {
            long p = pairs[i];
            sorted[bucketStart[(int) (p >>> 32)]++] = p;
        }
        // bucketStart[b] now holds the end of bucket b, which is where bucket b + 1 starts
        int from = 0;
        for (int b = 0; b <= maxLow; b++) {
            int to = bucketStart[b];
            sortBucket(sorted, from, to);
            from = to;
        }
        long[] t = pairs;
        pairs = sorted;
        sorted = t;
    }

    private static void sortBucket(long[] a, int from, int to) {
        if (to - from > SMALL_BUCKET) {
            Arrays.sort(a, from, to);
            return;
        }
        for (int i = from + 1; i < to; i++) {
            long v = a[i];
            int j = i - 1;
            while (j >= from && a[j] > v) {
                a[j + 1] = a[j];
                j--;
            }
            a[j + 1] = v;
        }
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
