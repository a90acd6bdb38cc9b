package crappy.collision;

/** The O(n²) reference the broad phase is tested and benchmarked against: every pair, tested directly. */
final class BruteForceBroadPhase {
    private BruteForceBroadPhase() {
    }

    static void findPairs(AabbSet moving, AabbSet statics, PairBuffer out) {
        out.clear();
        for (int i = 0; i < moving.size(); i++) {
            for (int j = i + 1; j < moving.size(); j++) {
                if (moving.overlaps(i, j) && moving.id(i) != moving.id(j)) {
                    out.add(moving.id(i), moving.id(j));
                }
            }
            for (int j = 0; j < statics.size(); j++) {
                if (moving.minX(i) <= statics.maxX(j) && statics.minX(j) <= moving.maxX(i)
                        && moving.minY(i) <= statics.maxY(j) && statics.minY(j) <= moving.maxY(i)
                        && moving.id(i) != statics.id(j)) {
                    out.add(moving.id(i), statics.id(j));
                }
            }
        }
        out.sortUnique();
    }
}
