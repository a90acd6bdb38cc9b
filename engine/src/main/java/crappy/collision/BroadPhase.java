package crappy.collision;

/**
 * Candidate pairs for one iteration: moving proxies (dynamic and kinematic bodies, rebuilt every
 * iteration) against each other by sort-and-sweep, and against the {@link StaticIndex}, built once.
 * Static–static pairs are never produced. No false negatives: every pair whose closed bounds
 * overlap is reported, exactly once, in id order.
 *
 * <p>Sort-and-sweep sorts the moving proxies by their lower bound along the axis on which their
 * centres are more spread out, then sweeps: each proxy is tested only against those whose interval
 * starts before its own ends. Cost is O(n log n) for the sort (near O(n) on the nearly sorted order
 * a coherent scene keeps from the last iteration) plus O(n + k) for the sweep, k being the number
 * of interval overlaps on the sweep axis. Reads: the moving {@link AabbSet}; writes: the pairs.
 */
public final class BroadPhase {
    private int[] order = new int[0];
    private int[] scratch = new int[0];
    private double[] keys = new double[0];
    private int lastSize = -1;

    /** Clears {@code out} and fills it with every overlapping moving–moving and moving–static pair, sorted. */
    public void findPairs(AabbSet moving, StaticIndex statics, PairBuffer out) {
        out.clear();
        int n = moving.size();
        ensureCapacity(n);
        boolean sweepX = centresSpreadMoreInX(moving);
        keepOrFillOrder(n);
        for (int i = 0; i < n; i++) {
            keys[i] = sweepX ? moving.minX(i) : moving.minY(i);
        }
        IndexSort.sort(order, 0, n, keys, moving, scratch);
        for (int a = 0; a < n; a++) {
            int i = order[a];
            double end = sweepX ? moving.maxX(i) : moving.maxY(i);
            for (int b = a + 1; b < n; b++) {
                int j = order[b];
                if (keys[j] > end) {
                    break;
                }
                if (moving.overlaps(i, j) && moving.id(i) != moving.id(j)) {
                    out.add(moving.id(i), moving.id(j));
                }
            }
            statics.query(moving.id(i), moving.minX(i), moving.minY(i), moving.maxX(i), moving.maxY(i), out);
        }
        out.sortUnique();
    }

    private void ensureCapacity(int n) {
        if (order.length < n) {
            int cap = Math.max(n, 2 * order.length);
            order = new int[cap];
            scratch = new int[cap];
            keys = new double[cap];
            lastSize = -1;
        }
    }

    /**
     * Keeps last iteration's sorted order when the proxy count is unchanged (the world adds proxies
     * in the same id order each iteration), so the sort sees nearly sorted input; otherwise starts
     * from 0..n-1. Either way the result is the same sorted order, so this only affects speed.
     */
    private void keepOrFillOrder(int n) {
        if (n != lastSize) {
            for (int i = 0; i < n; i++) {
                order[i] = i;
            }
            lastSize = n;
        }
    }

    private static boolean centresSpreadMoreInX(AabbSet s) {
        int n = s.size();
        if (n < 2) {
            return true;
        }
        double sx = 0;
        double sy = 0;
        double sxx = 0;
        double syy = 0;
        for (int i = 0; i < n; i++) {
            double cx = 0.5 * (s.minX(i) + s.maxX(i));
            double cy = 0.5 * (s.minY(i) + s.maxY(i));
            sx += cx;
            sy += cy;
            sxx += cx * cx;
            syy += cy * cy;
        }
        return sxx - sx * sx / n >= syy - sy * sy / n;
    }
}
