package crappy.world;

import java.util.List;
import java.util.function.ToIntFunction;

/** Lookups in lists kept in ascending id order (bodies are, in the world and in every snapshot). */
final class IdOrder {
    private IdOrder() {
    }

    /** Index of the item whose id is {@code id}, by binary search, or -1 when there is none. */
    static <T> int indexOf(List<T> items, ToIntFunction<T> idOf, int id) {
        int lo = 0;
        int hi = items.size() - 1;
        while (lo <= hi) {
            int mid = (lo + hi) >>> 1;
            int midId = idOf.applyAsInt(items.get(mid));
            if (midId < id) {
                lo = mid + 1;
            } else if (midId > id) {
                hi = mid - 1;
            } else {
                return mid;
            }
        }
        return -1;
    }
}
