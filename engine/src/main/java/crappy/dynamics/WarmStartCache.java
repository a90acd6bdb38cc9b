package crappy.dynamics;

import java.util.Arrays;

/**
 * What the contact solver carries from one iteration to the next, per contact point: the
 * accumulated normal and tangent impulses (warm starting: a resting stack starts each iteration
 * from last iteration's answer instead of from zero) and the static-friction anchors. Entries are
 * keyed by (pair key, feature id) and stored sorted by pair key, the order contacts are built in,
 * so lookups are a binary search and no hash map is iterated.
 *
 * <p>This is simulation state: {@link #capture()} and {@link #restore} are part of the world's
 * snapshot, so a restored world continues bit for bit.
 */
final class WarmStartCache {
    private Entries current = new Entries();
    private Entries next = new Entries();

    /** Where the last lookup's pair key starts; lookups made in ascending key order only move it forwards. */
    private int cursor;
    private long cursorKey = Long.MIN_VALUE;

    /** Starts a round of lookups (one iteration's contacts, in ascending pair-key order). */
    void beginLookups() {
        cursor = 0;
        cursorKey = Long.MIN_VALUE;
    }

    /**
     * Index of the first entry of the pair {@code pairKey}, or -1: looked up once per contact, not
     * per point. Contacts ask in ascending pair-key order, so the first entry with a key of at
     * least {@code pairKey} is found by walking on from the last one (a merge of two sorted lists,
     * one step per cached point passed) instead of a binary search; an out-of-order key falls back
     * to the binary search. Either way it is the same entry.
     */
    int findPair(long pairKey) {
        Entries e = current;
        int lo;
        if (pairKey >= cursorKey) {
            lo = cursor;
            while (lo < e.size && e.pairKey[lo] < pairKey) {
                lo++;
            }
        } else {
            lo = firstAtLeast(e, pairKey);
        }
        cursor = lo;
        cursorKey = pairKey;
        return lo < e.size && e.pairKey[lo] == pairKey ? lo : -1;
    }

    /**
     * Index of the entry of feature {@code featureId} among the entries of the pair that starts at
     * {@code first} ({@link #findPair}; -1 for none), or -1: a match within the pair's manifold,
     * at most {@link ContactSet#MAX_POINTS} entries.
     */
    int findPoint(int first, int featureId) {
        if (first < 0) {
            return -1;
        }
        Entries e = current;
        long key = e.pairKey[first];
        for (int i = first; i < e.size && e.pairKey[i] == key; i++) {
            if (e.featureId[i] == featureId) {
                return i;
            }
        }
        return -1;
    }

    private static int firstAtLeast(Entries e, long pairKey) {
        int lo = 0;
        int hi = e.size;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (e.pairKey[mid] < pairKey) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    double normalImpulse(int i) {
        return current.value(i, Entries.NORMAL);
    }

    double tangentImpulse(int i) {
        return current.value(i, Entries.TANGENT);
    }

    boolean anchored(int i) {
        return current.anchored[i];
    }

    double anchorAx(int i) {
        return current.value(i, Entries.ANCHOR_AX);
    }

    double anchorAy(int i) {
        return current.value(i, Entries.ANCHOR_AY);
    }

    double anchorBx(int i) {
        return current.value(i, Entries.ANCHOR_BX);
    }

    double anchorBy(int i) {
        return current.value(i, Entries.ANCHOR_BY);
    }

    /** Replaces the cache with the points of {@code set}'s contacts, which are in pair-key order. */
    void store(ContactSet set) {
        beginStore(set);
        double[] d = set.data;
        for (int k = 0; k < set.count; k++) {
            if (set.sensorOnly[k]) {
                continue;
            }
            for (int i = 0; i < set.pointCount[k]; i++) {
                int p = ContactSet.point(k, i);
                add(set, k, i, d[p + ContactSet.NORMAL_IMPULSE], d[p + ContactSet.TANGENT_IMPULSE]);
            }
        }
        endStore();
    }

    /**
     * Starts replacing the cache with points of {@code set}'s contacts: {@link #add} them in
     * pair-key order, then {@link #endStore}.
     */
    void beginStore(ContactSet set) {
        next.size = 0;
        next.reserve(points(set));
    }

    /**
     * The next point of the replacement: point {@code i} of contact {@code k} of {@code set}, with
     * its impulses, its sliding flag set and its anchors.
     */
    void add(ContactSet set, int k, int i, double normal, double tangent) {
        int q = k * ContactSet.MAX_POINTS + i;
        next.add(set.pairKey[k], set.featureId[q], normal, tangent, set.anchored[q] && !set.sliding[q],
                set.anchorAx[q], set.anchorAy[q], set.anchorBx[q], set.anchorBy[q]);
    }

    /** The replacement becomes the cache. */
    void endStore() {
        Entries e = next;
        next = current;
        current = e;
        beginLookups();
    }

    /** How many points {@code set}'s contacts have: the entries are grown once to that, not doubled point by point. */
    private static int points(ContactSet set) {
        int n = 0;
        for (int k = 0; k < set.count; k++) {
            n += set.pointCount[k];
        }
        return n;
    }

    /** An immutable copy of the cache. */
    WarmStartState capture() {
        return new WarmStartState(current.copy());
    }

    void restore(WarmStartState state) {
        beginLookups();
        current = state.entries().copy();
        next = new Entries();
    }

    /**
     * Primitive columns of the cache: the key and feature id that find an entry, its anchored
     * flag, and its six values (impulses, then anchors) side by side in {@link #values}, since a
     * store writes and a lookup reads them together.
     */
    static final class Entries {
        static final int NORMAL = 0;
        static final int TANGENT = 1;
        static final int ANCHOR_AX = 2;
        static final int ANCHOR_AY = 3;
        static final int ANCHOR_BX = 4;
        static final int ANCHOR_BY = 5;
        static final int VALUES = 6;

        int size;
        long[] pairKey = new long[16];
        int[] featureId = new int[16];
        boolean[] anchored = new boolean[16];
        /** Per entry at {@code entry · VALUES}: normal and tangent impulse, anchors ax, ay, bx, by. */
        double[] values = new double[16 * VALUES];

        void add(long key, int feature, double n, double t, boolean anchor, double ax, double ay, double bx,
                double by) {
            if (size == pairKey.length) {
                grow(size * 2);
            }
            pairKey[size] = key;
            featureId[size] = feature;
            anchored[size] = anchor;
            int at = size * VALUES;
            values[at + NORMAL] = n;
            values[at + TANGENT] = t;
            values[at + ANCHOR_AX] = ax;
            values[at + ANCHOR_AY] = ay;
            values[at + ANCHOR_BX] = bx;
            values[at + ANCHOR_BY] = by;
            size++;
        }

        double value(int entry, int which) {
            return values[entry * VALUES + which];
        }

        void reserve(int n) {
            if (pairKey.length < n) {
                grow(Math.max(n, 2 * pairKey.length));
            }
        }

        private void grow(int n) {
            pairKey = Arrays.copyOf(pairKey, n);
            featureId = Arrays.copyOf(featureId, n);
            anchored = Arrays.copyOf(anchored, n);
            values = Arrays.copyOf(values, n * VALUES);
        }

        Entries copy() {
            Entries c = new Entries();
            c.grow(Math.max(16, size));
            c.size = size;
            System.arraycopy(pairKey, 0, c.pairKey, 0, size);
            System.arraycopy(featureId, 0, c.featureId, 0, size);
            System.arraycopy(anchored, 0, c.anchored, 0, size);
            System.arraycopy(values, 0, c.values, 0, size * VALUES);
            return c;
        }
    }
}
