package crappy.collision;

import java.util.Arrays;

/**
 * The broad phase across iterations: the same pairs as {@link BroadPhase}, bit for bit and in the
 * same order, without sweeping again while nothing has moved far.
 *
 * <p>As in Box2D, each moving proxy is kept with an enlarged box, its box grown by
 * {@link #ENLARGEMENT} on every side, and the pairs of the enlarged boxes (moving against moving,
 * statics and sleepers, found by the {@link BroadPhase} sweep) are kept in id order. While every
 * moving box still lies inside its enlarged box and the static and asleep proxies are those the
 * pairs were found with, every pair whose boxes overlap is among the kept pairs (boxes inside
 * overlapping-or-not enlarged boxes can only overlap if those do), so the iteration's pairs are
 * the kept pairs whose own boxes overlap, tested with the very comparisons of the sweep and the
 * static query: the same set, and already in id order. A box that has left its enlarged box is
 * enlarged afresh around where it is now, and the kept pairs are found again.
 *
 * <p>When the kept pairs have to be found again in two iterations running (a scene in free fall,
 * where boxes leave theirs every iteration), keeping them only adds work, so the next
 * {@link #DIRECT_ITERATIONS} iterations sweep the boxes themselves, as {@link BroadPhase} alone
 * does; so does every iteration with fewer than {@link #FEWEST_KEPT} moving proxies. Either way the
 * pairs are the same; the choice depends on the simulation only, never on timing.
 *
 * <p>Reads the moving {@link AabbSet} (ids: small dense body indexes) and the two fixed indexes;
 * writes the pairs. Allocates nothing once its arrays have grown to the scene.
 */
public final class EnlargedPairs {
    /** How far (m) a moving proxy's box is grown on every side when it is enlarged (Box2D's margin). */
    static final double ENLARGEMENT = 0.1;
    /** Iterations swept directly after the kept pairs lasted no iteration. */
    static final int DIRECT_ITERATIONS = 8;
    /**
     * Fewer moving proxies than this are swept directly: the sweep of a handful (a ship and its
     * payload) costs less than checking and filtering kept pairs.
     */
    static final int FEWEST_KEPT = 16;

    private final BroadPhase sweep = new BroadPhase();
    private final AabbSet enlarged = new AabbSet();
    private final PairBuffer kept = new PairBuffer();
    /** Whether {@link #kept} holds the pairs of {@link #enlarged} with the fixed indexes seen. */
    private boolean keeping;
    private StaticIndex seenStatics;
    private long seenStaticsGeneration;
    private StaticIndex seenSleepers;
    private long seenSleepersGeneration;
    /** Whether the last iteration had to find the kept pairs again. */
    private boolean foundLastIteration;
    private int directLeft;
    /**
     * Every proxy's own box by id: the moving ones this iteration, the fixed ones as indexed. The
     * four bounds of id {@code i} sit together at {@code 4 * i} ({@link #MIN_X} ...), so testing a
     * kept pair reads one or two cache lines rather than four or eight.
     */
    private double[] boxes = new double[4 * 16];
    private static final int MIN_X = 0;
    private static final int MIN_Y = 1;
    private static final int MAX_X = 2;
    private static final int MAX_Y = 3;

    /**
     * Clears {@code out} and fills it with every overlapping moving–moving, moving–static and
     * moving–sleeper pair, in id order: exactly {@link BroadPhase#findPairs(AabbSet, StaticIndex,
     * StaticIndex, PairBuffer)}'s result.
     */
    public void findPairs(AabbSet moving, StaticIndex statics, StaticIndex sleepers, PairBuffer out) {
        if (directLeft > 0 || moving.size() < FEWEST_KEPT) {
            directLeft = Math.max(0, directLeft - 1);
            keeping = false;
            sweep.findPairs(moving, statics, sleepers, out);
            return;
        }
        boolean fixedSame = keeping && statics == seenStatics && statics.generation() == seenStaticsGeneration
                && sleepers == seenSleepers && sleepers.generation() == seenSleepersGeneration;
        boolean inside = recordMoving(moving);
        if (!fixedSame || !inside) {
            if (foundLastIteration) {
                foundLastIteration = false;
                directLeft = DIRECT_ITERATIONS - 1;
                keeping = false;
                sweep.findPairs(moving, statics, sleepers, out);
                return;
            }
            findKept(moving, statics, sleepers, fixedSame);
            foundLastIteration = true;
        } else {
            foundLastIteration = false;
        }
        keepOverlapping(out);
    }

    /**
     * Writes each moving proxy's box into the by-id table; true when the proxies are those of
     * {@link #enlarged}, in the same order, each inside its enlarged box.
     */
    private boolean recordMoving(AabbSet moving) {
        int n = moving.size();
        boolean inside = keeping && n == enlarged.size();
        for (int i = 0; i < n; i++) {
            int id = moving.id(i);
            ensureId(id);
            double x0 = moving.minX(i);
            double y0 = moving.minY(i);
            double x1 = moving.maxX(i);
            double y1 = moving.maxY(i);
            record(id, x0, y0, x1, y1);
            inside &= i < enlarged.size() && enlarged.id(i) == id & enlarged.minX(i) <= x0
                    & enlarged.minY(i) <= y0 & x1 <= enlarged.maxX(i) & y1 <= enlarged.maxY(i);
        }
        return inside;
    }

    /**
     * Enlarges the boxes that left theirs (every box when the proxies changed), records the fixed
     * proxies' boxes when their indexes changed, and sweeps the enlarged boxes for the kept pairs.
     */
    private void findKept(AabbSet moving, StaticIndex statics, StaticIndex sleepers, boolean fixedSame) {
        int n = moving.size();
        boolean sameProxies = keeping && n == enlarged.size();
        for (int i = 0; sameProxies && i < n; i++) {
            sameProxies = enlarged.id(i) == moving.id(i);
        }
        if (!sameProxies) {
            enlarged.clear();
            enlarged.reserve(n);
            for (int i = 0; i < n; i++) {
                enlarged.add(moving.id(i), 0.0, 0.0, 0.0, 0.0);
                enlargeAround(moving, i);
            }
        } else {
            for (int i = 0; i < n; i++) {
                if (!(enlarged.minX(i) <= moving.minX(i) & enlarged.minY(i) <= moving.minY(i)
                        & moving.maxX(i) <= enlarged.maxX(i) & moving.maxY(i) <= enlarged.maxY(i))) {
                    enlargeAround(moving, i);
                }
            }
        }
        if (!fixedSame) {
            recordFixed(statics);
            recordFixed(sleepers);
            seenStatics = statics;
            seenStaticsGeneration = statics.generation();
            seenSleepers = sleepers;
            seenSleepersGeneration = sleepers.generation();
        }
        sweep.findPairs(enlarged, statics, sleepers, kept);
        keeping = true;
    }

    private void enlargeAround(AabbSet moving, int i) {
        enlarged.set(i, moving.minX(i) - ENLARGEMENT, moving.minY(i) - ENLARGEMENT, moving.maxX(i) + ENLARGEMENT,
                moving.maxY(i) + ENLARGEMENT);
    }

    private void recordFixed(StaticIndex index) {
        AabbSet p = index.proxies();
        for (int i = 0, n = p.size(); i < n; i++) {
            int id = p.id(i);
            ensureId(id);
            record(id, p.minX(i), p.minY(i), p.maxX(i), p.maxY(i));
        }
    }

    private void record(int id, double x0, double y0, double x1, double y1) {
        int at = 4 * id;
        boxes[at + MIN_X] = x0;
        boxes[at + MIN_Y] = y0;
        boxes[at + MAX_X] = x1;
        boxes[at + MAX_Y] = y1;
    }

    /**
     * The kept pairs whose own boxes overlap, in the kept (id) order. The comparisons are those of
     * {@link AabbSet#overlaps} and {@link StaticIndex#query}: closed intervals, so the same pairs.
     */
    private void keepOverlapping(PairBuffer out) {
        out.clear();
        int n = kept.size();
        out.reserve(n);
        double[] box = boxes;
        for (int k = 0; k < n; k++) {
            int a = 4 * kept.lowId(k);
            int b = 4 * kept.highId(k);
            out.addPackedIf(kept.packed(k), box[a + MIN_X] <= box[b + MAX_X] & box[b + MIN_X] <= box[a + MAX_X]
                    & box[a + MIN_Y] <= box[b + MAX_Y] & box[b + MIN_Y] <= box[a + MAX_Y]);
        }
    }

    private void ensureId(int id) {
        if (4 * id >= boxes.length) {
            boxes = Arrays.copyOf(boxes, 4 * Math.max(id + 1, boxes.length / 2));
        }
    }
}
