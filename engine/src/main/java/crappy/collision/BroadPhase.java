package crappy.collision;

import java.util.Arrays;

/**
 * Candidate pairs for one iteration: moving proxies (dynamic and kinematic bodies, rebuilt every
 * iteration) against each other, and against the {@link StaticIndex}, built once. Static–static
 * pairs are never produced. No false negatives: every pair whose closed bounds overlap is
 * reported, exactly once, in id order.
 *
 * <p>Moving proxies: row-partitioned sort-and-sweep. The plane is cut into horizontal rows about
 * twice the mean proxy height; each proxy is listed in every row it spans, in order of lower x
 * bound (one sort of all proxies, started from the last call's order, so each row comes out
 * sorted), each row is swept, and a pair is reported only in the first row both share, so it is
 * reported once. A plain sweep along one axis costs O(n^1.5) for bodies spread over a plane (each
 * interval overlaps √n others); with rows of a few proxies' height the overlaps per proxy stay
 * bounded, so the cost is O(n log n) for the sort (near O(n) when little moved) plus O(n + pairs)
 * for the sweeps. Proxies
 * spanning more than {@link #MAX_ROWS} rows (long walls on kinematic bodies) are tested against
 * every proxy directly. Each moving proxy then queries the static index, in row order so
 * consecutive queries are near each other. Reads: the moving {@link AabbSet} and the static index;
 * writes: the pairs.
 */
public final class BroadPhase {
    /** A proxy spanning more rows than this is handled directly rather than listed in each row. */
    static final int MAX_ROWS = 8;

    private int[] firstRow = new int[0];
    private int[] lastRow = new int[0];
    private double[] keys = new double[0];
    private int[] big = new int[0];
    private int[] rowStart = new int[0];
    private int[] rowCursor = new int[0];
    private int[] entries = new int[0];
    /**
     * Proxy indices in (lower x bound, id) order, kept from the last call as the starting point of
     * the next sort: bodies move little per iteration, so the order is nearly right already.
     */
    private int[] order = new int[0];
    private int[] orderScratch = new int[0];
    private int orderSize;

    /** Clears {@code out} and fills it with every overlapping moving–moving and moving–static pair, sorted. */
    public void findPairs(AabbSet moving, StaticIndex statics, PairBuffer out) {
        findPairs(moving, statics, StaticIndex.EMPTY, out);
    }

    /**
     * As {@link #findPairs(AabbSet, StaticIndex, PairBuffer)}, with a second fixed index whose
     * proxies pair with moving ones but never with each other or with the statics: the asleep
     * bodies, which cannot disturb one another or what they rest on.
     */
    public void findPairs(AabbSet moving, StaticIndex statics, StaticIndex sleepers, PairBuffer out) {
        out.clear();
        // without a moving proxy there is no pair (fixed proxies never pair with each other), and
        // nothing to sort: an update in which every body sleeps ends here
        if (moving.size() > 0) {
            movingPairs(moving, statics, sleepers, out);
            out.sortUnique();
        }
    }

    private void movingPairs(AabbSet s, StaticIndex statics, StaticIndex sleepers, PairBuffer out) {
        int n = s.size();
        ensureProxies(n);
        double low = Double.POSITIVE_INFINITY;
        double high = Double.NEGATIVE_INFINITY;
        double sumHeight = 0.0;
        for (int i = 0; i < n; i++) {
            low = Math.min(low, s.minY(i));
            high = Math.max(high, s.maxY(i));
            sumHeight += s.maxY(i) - s.minY(i);
            keys[i] = s.minX(i);
        }
        double extent = high - low;
        double rowHeight = 2.0 * sumHeight / n;
        // at most 4n rows, so the per-row tables stay O(n) however far apart the bodies are
        if (!(rowHeight > 0.0) || extent / rowHeight > 4.0 * n) {
            rowHeight = extent > 0.0 ? extent / (4.0 * n) : 1.0;
        }
        int rows = (int) Math.min(4L * n, (long) (extent / rowHeight) + 1);
        int bigCount = assignRows(s, low, rowHeight, rows);
        sortByLowerX(s, n);
        fillRows(n, rows);
        for (int r = 0; r < rows; r++) {
            sweepRow(s, r, out);
            queryStatics(s, r, statics, out);
            queryStatics(s, r, sleepers, out);
        }
        for (int k = 0; k < bigCount; k++) {
            int i = big[k];
            statics.query(s.id(i), s.minX(i), s.minY(i), s.maxX(i), s.maxY(i), out);
            sleepers.query(s.id(i), s.minX(i), s.minY(i), s.maxX(i), s.maxY(i), out);
            for (int j = 0; j < n; j++) {
                boolean jBig = firstRow[j] < 0;
                if (j != i && (!jBig || j > i) && s.overlaps(i, j) && s.id(i) != s.id(j)) {
                    out.add(s.id(i), s.id(j));
                }
            }
        }
    }

    /** Rows spanned by each proxy; a proxy spanning too many is marked big (firstRow = -1). Returns the big count. */
    private int assignRows(AabbSet s, double low, double rowHeight, int rows) {
        int bigCount = 0;
        for (int i = 0; i < s.size(); i++) {
            int first = Math.min(rows - 1, (int) ((s.minY(i) - low) / rowHeight));
            int last = Math.min(rows - 1, (int) ((s.maxY(i) - low) / rowHeight));
            if (last - first + 1 > MAX_ROWS) {
                firstRow[i] = -1;
                lastRow[i] = -2;
                big[bigCount++] = i;
            } else {
                firstRow[i] = first;
                lastRow[i] = last;
            }
        }
        return bigCount;
    }

    /**
     * Sorts {@link #order} by lower x bound, ties by id, starting from last call's order (or index
     * order when the proxy count changed). The merge sort skips halves already in order, so on
     * the nearly sorted order of a scene that moved a little this is close to one pass.
     */
    private void sortByLowerX(AabbSet s, int n) {
        if (orderSize != n) {
            for (int i = 0; i < n; i++) {
                order[i] = i;
            }
            orderSize = n;
        }
        IndexSort.sort(order, 0, n, keys, s, orderScratch);
    }

    /**
     * Counting sort of (row, proxy) entries by row, taking proxies in {@link #order}, so each row
     * comes out sorted by lower x bound (ties by id) as the sweep needs, without sorting rows.
     */
    private void fillRows(int n, int rows) {
        if (rowStart.length < rows + 1) {
            rowStart = new int[Math.max(rows + 1, 2 * rowStart.length)];
            rowCursor = new int[rowStart.length];
        }
        Arrays.fill(rowStart, 0, rows + 1, 0);
        int total = 0;
        for (int i = 0; i < n; i++) {
            for (int r = firstRow[i]; r <= lastRow[i]; r++) {
                rowStart[r + 1]++;
                total++;
            }
        }
        for (int r = 0; r < rows; r++) {
            rowStart[r + 1] += rowStart[r];
        }
        if (entries.length < total) {
            entries = new int[Math.max(total, 2 * entries.length)];
        }
        System.arraycopy(rowStart, 0, rowCursor, 0, rows);
        for (int k = 0; k < n; k++) {
            int i = order[k];
            for (int r = firstRow[i]; r <= lastRow[i]; r++) {
                entries[rowCursor[r]++] = i;
            }
        }
    }

    private void sweepRow(AabbSet s, int row, PairBuffer out) {
        int end = rowStart[row + 1];
        for (int a = rowStart[row]; a < end; a++) {
            int i = entries[a];
            double reach = s.maxX(i);
            for (int b = a + 1; b < end; b++) {
                int j = entries[b];
                if (s.minX(j) > reach) {
                    break;
                }
                // report in the first row both span, so a pair sharing several rows appears once.
                // The tests are combined without short-circuits: whether boxes of neighbouring rows
                // meet is close to a coin toss, which a branch per test would mispredict
                boolean firstShared = Math.max(firstRow[i], firstRow[j]) == row;
                if (firstShared & s.overlaps(i, j) & s.id(i) != s.id(j)) {
                    out.add(s.id(i), s.id(j));
                }
            }
        }
    }

    /**
     * Static pairs of the proxies whose first row is {@code row}, in the row's x order: queries
     * that follow each other are close in space, so the tree nodes they visit are still in cache.
     */
    private void queryStatics(AabbSet s, int row, StaticIndex statics, PairBuffer out) {
        for (int a = rowStart[row], end = rowStart[row + 1]; a < end; a++) {
            int i = entries[a];
            if (firstRow[i] == row) {
                statics.query(s.id(i), s.minX(i), s.minY(i), s.maxX(i), s.maxY(i), out);
            }
        }
    }

    private void ensureProxies(int n) {
        if (firstRow.length < n) {
            int cap = Math.max(n, 2 * firstRow.length);
            firstRow = new int[cap];
            lastRow = new int[cap];
            keys = new double[cap];
            order = new int[cap];
            orderScratch = new int[cap];
            orderSize = -1;
        }
        if (big.length < n) {
            big = new int[Math.max(n, 2 * big.length)];
        }
    }
}
