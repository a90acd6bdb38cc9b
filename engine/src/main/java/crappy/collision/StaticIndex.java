package crappy.collision;

import crappy.geometry.Aabb;
import java.util.Collection;
import java.util.function.Function;
import java.util.function.ToIntFunction;

/**
 * A bounding-volume tree over static geometry, built once from the static bodies by
 * {@link #of}, queried every iteration; or, for proxies that change now and then (the asleep
 * bodies), made by {@link #empty()} and refilled in place by {@link #rebuild}, which reuses its
 * arrays once they are big enough, so falling asleep and waking allocate nothing in steady state.
 *
 * <p>Built top-down: each node splits its proxies at the median centre along the longer side of
 * their centres' bounds, ties broken by id, so the tree depends only on the input and not on any
 * hash or memory address. Median splits keep depth at log₂(n); a query costs O(log n + hits) for
 * well-spread geometry. Unlike a quadtree, which files a proxy that straddles a split in several
 * cells, a proxy lives in exactly one leaf, so nothing is tested twice and the cost cannot exceed that of a linear scan plus the node visits.
 */
public final class StaticIndex {
    private static final int LEAF_SIZE = 4;
    public static final StaticIndex EMPTY = new StaticIndex(new AabbSet());

    private final AabbSet proxies = new AabbSet();
    private int[] order = new int[0];
    private double[] keys = new double[0];
    private int[] scratch = new int[0];
    private int nodeCount;
    /** Node bounds interleaved (minX, minY, maxX, maxY per node) so a node test touches one cache line. */
    private double[] bounds;
    /** Inner node: index of the left child (right = left + 1 is not assumed); leaf: -1. */
    private int[] left;
    private int[] right;
    private int[] first;
    private int[] count;
    private int[] stack;
    /** Counts the fillings of this index, so a user of its proxies can tell that they changed. */
    private long generation;

    private StaticIndex(AabbSet source) {
        stack = new int[64];
        fill(source);
    }

    /** The index of the given proxies (copied; later changes to {@code proxies} do not affect it). */
    public static StaticIndex of(AabbSet proxies) {
        return new StaticIndex(proxies);
    }

    /** A new empty index, for {@link #rebuild} (unlike {@link #EMPTY}, which is shared and never changes). */
    public static StaticIndex empty() {
        return new StaticIndex(new AabbSet());
    }

    /** Replaces the proxies by a copy of {@code source}; the tree is the one {@link #of} would build. */
    public void rebuild(AabbSet source) {
        if (this == EMPTY) {
            throw new IllegalStateException("StaticIndex.EMPTY is shared and cannot be rebuilt; use StaticIndex.empty()");
        }
        fill(source);
    }

    /**
     * Makes room for {@code capacity} proxies, so a {@link #rebuild} with up to that many allocates
     * nothing: the world reserves room for all its bodies when its body list changes, so that
     * bodies falling asleep (the sleepers' index) never allocate.
     */
    public void reserve(int capacity) {
        if (this == EMPTY) {
            throw new IllegalStateException("StaticIndex.EMPTY is shared and cannot be reserved; use StaticIndex.empty()");
        }
        proxies.reserve(capacity);
        ensureRoom(capacity);
    }

    private void fill(AabbSet source) {
        generation++;
        proxies.clear();
        proxies.reserve(source.size());
        for (int i = 0; i < source.size(); i++) {
            proxies.add(source.id(i), source.minX(i), source.minY(i), source.maxX(i), source.maxY(i));
        }
        int n = proxies.size();
        ensureRoom(n);
        for (int i = 0; i < n; i++) {
            order[i] = i;
        }
        nodeCount = 0;
        if (n > 0) {
            build(0, n, keys, scratch);
        }
    }

    /** Room for the order, sort scratch and nodes of {@code n} proxies (a tree of n leaves has under 2n nodes). */
    private void ensureRoom(int n) {
        if (order.length < n) {
            order = new int[n];
            keys = new double[n];
            scratch = new int[n];
        }
        int maxNodes = Math.max(1, 2 * n);
        if (left == null || left.length < maxNodes) {
            bounds = new double[4 * maxNodes];
            left = new int[maxNodes];
            right = new int[maxNodes];
            first = new int[maxNodes];
            count = new int[maxNodes];
        }
    }

    /** The index of {@code items}, each with its id and world bounds. */
    public static <T> StaticIndex of(Collection<T> items, ToIntFunction<T> id, Function<T, Aabb> bounds) {
        AabbSet set = new AabbSet();
        for (T item : items) {
            set.add(id.applyAsInt(item), bounds.apply(item));
        }
        return new StaticIndex(set);
    }

    public int size() {
        return proxies.size();
    }

    /** The indexed proxies; read only. */
    AabbSet proxies() {
        return proxies;
    }

    /** How many times the proxies have been (re)placed: another value means other proxies. */
    long generation() {
        return generation;
    }

    private int build(int from, int to, double[] keys, int[] scratch) {
        int node = nodeCount++;
        double minX = Double.POSITIVE_INFINITY;
        double minY = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY;
        double maxY = Double.NEGATIVE_INFINITY;
        double cMinX = Double.POSITIVE_INFINITY;
        double cMinY = Double.POSITIVE_INFINITY;
        double cMaxX = Double.NEGATIVE_INFINITY;
        double cMaxY = Double.NEGATIVE_INFINITY;
        for (int k = from; k < to; k++) {
            int p = order[k];
            minX = Math.min(minX, proxies.minX(p));
            minY = Math.min(minY, proxies.minY(p));
            maxX = Math.max(maxX, proxies.maxX(p));
            maxY = Math.max(maxY, proxies.maxY(p));
            double cx = 0.5 * (proxies.minX(p) + proxies.maxX(p));
            double cy = 0.5 * (proxies.minY(p) + proxies.maxY(p));
            cMinX = Math.min(cMinX, cx);
            cMinY = Math.min(cMinY, cy);
            cMaxX = Math.max(cMaxX, cx);
            cMaxY = Math.max(cMaxY, cy);
        }
        bounds[4 * node] = minX;
        bounds[4 * node + 1] = minY;
        bounds[4 * node + 2] = maxX;
        bounds[4 * node + 3] = maxY;
        first[node] = from;
        count[node] = to - from;
        if (to - from <= LEAF_SIZE) {
            left[node] = -1;
            right[node] = -1;
            return node;
        }
        boolean splitX = cMaxX - cMinX >= cMaxY - cMinY;
        for (int k = from; k < to; k++) {
            int p = order[k];
            keys[p] = splitX ? proxies.minX(p) + proxies.maxX(p) : proxies.minY(p) + proxies.maxY(p);
        }
        IndexSort.sort(order, from, to, keys, proxies, scratch);
        int mid = (from + to) >>> 1;
        left[node] = build(from, mid, keys, scratch);
        right[node] = build(mid, to, keys, scratch);
        return node;
    }

    /**
     * Reports the id of every static proxy whose bounds overlap the query box (closed intervals),
     * paired with {@code queryId}, into {@code out}. Allocation-free once the stack has grown.
     */
    public void query(int queryId, double minX, double minY, double maxX, double maxY, PairBuffer out) {
        if (proxies.size() == 0) {
            return;
        }
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            int node = stack[--top];
            int b = 4 * node;
            if (bounds[b] > maxX || minX > bounds[b + 2] || bounds[b + 1] > maxY || minY > bounds[b + 3]) {
                continue;
            }
            if (left[node] < 0) {
                for (int k = first[node], end = first[node] + count[node]; k < end; k++) {
                    int p = order[k];
                    if (proxies.minX(p) <= maxX && minX <= proxies.maxX(p)
                            && proxies.minY(p) <= maxY && minY <= proxies.maxY(p)
                            && proxies.id(p) != queryId) {
                        out.add(queryId, proxies.id(p));
                    }
                }
                continue;
            }
            if (top + 2 > stack.length) {
                stack = java.util.Arrays.copyOf(stack, stack.length * 2);
            }
            stack[top++] = right[node];
            stack[top++] = left[node];
        }
    }
}
