package crappy.collision;

/**
 * Stable merge sort of proxy indices by a double key, ties broken by proxy id. Written out (rather
 * than sorting boxed indices with a comparator) so the per-iteration sort allocates nothing; O(n
 * log n) worst case, and close to O(n) on input that is already nearly in order (rows of bodies
 * created left to right), because halves that are already in order are not merged.
 */
final class IndexSort {
    private IndexSort() {
    }

    static void sort(int[] idx, int from, int to, double[] keys, AabbSet proxies, int[] scratch) {
        if (to - from < 2) {
            return;
        }
        if (to - from <= 16) {
            insertion(idx, from, to, keys, proxies);
            return;
        }
        int mid = (from + to) >>> 1;
        sort(idx, from, mid, keys, proxies, scratch);
        sort(idx, mid, to, keys, proxies, scratch);
        if (!less(idx[mid], idx[mid - 1], keys, proxies)) {
            return; // halves already in order: nothing to merge
        }
        System.arraycopy(idx, from, scratch, from, to - from);
        int i = from;
        int j = mid;
        for (int k = from; k < to; k++) {
            if (j >= to || (i < mid && !less(scratch[j], scratch[i], keys, proxies))) {
                idx[k] = scratch[i++];
            } else {
                idx[k] = scratch[j++];
            }
        }
    }

    private static void insertion(int[] idx, int from, int to, double[] keys, AabbSet proxies) {
        for (int i = from + 1; i < to; i++) {
            int v = idx[i];
            int j = i - 1;
            while (j >= from && less(v, idx[j], keys, proxies)) {
                idx[j + 1] = idx[j];
                j--;
            }
            idx[j + 1] = v;
        }
    }

    private static boolean less(int a, int b, double[] keys, AabbSet proxies) {
        int c = Double.compare(keys[a], keys[b]);
        return c < 0 || (c == 0 && proxies.id(a) < proxies.id(b));
    }
}
