package crappy.dynamics;

import static crappy.dynamics.WarmStartCache.Entries.ANCHOR_AX;
import static crappy.dynamics.WarmStartCache.Entries.ANCHOR_AY;
import static crappy.dynamics.WarmStartCache.Entries.ANCHOR_BX;
import static crappy.dynamics.WarmStartCache.Entries.ANCHOR_BY;
import static crappy.dynamics.WarmStartCache.Entries.NORMAL;
import static crappy.dynamics.WarmStartCache.Entries.TANGENT;

import java.util.ArrayList;
import java.util.List;

/**
 * A captured contact warm-start cache (impulses and friction anchors per contact point), part of a
 * world's full state. Immutable: restoring copies it again.
 */
public final class WarmStartState {
    public static final WarmStartState EMPTY = new WarmStartState(new WarmStartCache.Entries());

    private final WarmStartCache.Entries entries;

    WarmStartState(WarmStartCache.Entries entries) {
        this.entries = entries;
    }

    WarmStartCache.Entries entries() {
        return entries;
    }

    /** Number of cached contact points. */
    public int size() {
        return entries.size;
    }

    /**
     * One cached contact point, as plain values, so a state can be written out (trace keyframes)
     * and read back in another process. The anchors mean something only when {@code anchored}:
     * otherwise the solver never reads them and they hold whatever the cache's reused storage last
     * held there (a point that slid, an earlier contact), so two states that continue identically
     * may differ in them.
     */
    public record Point(long pairKey, int featureId, double normalImpulse, double tangentImpulse, boolean anchored,
            double anchorAx, double anchorAy, double anchorBx, double anchorBy) {
    }

    /** The cached points in cache order (sorted by pair key). */
    public List<Point> points() {
        List<Point> points = new ArrayList<>(entries.size);
        for (int i = 0; i < entries.size; i++) {
            points.add(new Point(entries.pairKey[i], entries.featureId[i], entries.value(i, NORMAL),
                    entries.value(i, TANGENT), entries.anchored[i], entries.value(i, ANCHOR_AX),
                    entries.value(i, ANCHOR_AY), entries.value(i, ANCHOR_BX), entries.value(i, ANCHOR_BY)));
        }
        return points;
    }

    /**
     * The state holding exactly {@code points}, which must be in pair-key order as {@link #points()}
     * gives them (the cache looks entries up by binary search on that order).
     */
    public static WarmStartState of(List<Point> points) {
        WarmStartCache.Entries e = new WarmStartCache.Entries();
        long previous = Long.MIN_VALUE;
        for (Point p : points) {
            if (p.pairKey() < previous) {
                throw new IllegalArgumentException("warm-start points must be in pair-key order but " + p.pairKey()
                        + " follows " + previous);
            }
            previous = p.pairKey();
            e.add(p.pairKey(), p.featureId(), p.normalImpulse(), p.tangentImpulse(), p.anchored(), p.anchorAx(),
                    p.anchorAy(), p.anchorBx(), p.anchorBy());
        }
        return new WarmStartState(e);
    }
}
