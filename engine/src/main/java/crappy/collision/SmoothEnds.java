package crappy.collision;

import java.util.Arrays;
import java.util.Comparator;

/**
 * Which ends of static edges join a neighbouring edge smoothly, computed once with the static
 * index. Level outlines are chains of edges; without this, a box sliding along a floor made of
 * several edges meets the next edge's start point with its leading face and catches on every seam
 * (a "ghost" contact: the end circle pushes back although the surface is flat).
 *
 * <p>An edge's end joins the start of another edge when the two points coincide (to 1e-9 relative)
 * and the chain turns towards the solid side or not at all: cross(d₁, d₂) ≥ 0 up to 1e-9 of the
 * lengths, d being the edge directions (a floor followed by a rising slope is a valley; by a falling
 * slope a ridge). At such a joint the neighbour's face already holds everything that the end circle
 * would, so both ends are marked smooth. Ridges keep their end circles: that is what lets a body roll
 * over the top. Edges joined end to end with opposite windings face different ways and are not joined.
 */
public final class SmoothEnds {
    public static final int START = WorldPolygon.SMOOTH_START;
    public static final int END = WorldPolygon.SMOOTH_END;
    private static final double TOLERANCE = 1e-9;

    private SmoothEnds() {
    }

    /** Flags per edge (bit {@link #START}, bit {@link #END}) for edges i from (sx, sy)[i] to (ex, ey)[i], world space. */
    public static int[] of(double[] sx, double[] sy, double[] ex, double[] ey) {
        int n = sx.length;
        int[] flags = new int[n];
        Integer[] byStartX = new Integer[n];
        for (int i = 0; i < n; i++) {
            byStartX[i] = i;
        }
        // sorted by start x, ties by index: a total order, so the result never depends on sort details
        Arrays.sort(byStartX, Comparator.<Integer>comparingDouble(i -> sx[i]).thenComparingInt(i -> i));
        double[] keys = new double[n];
        for (int k = 0; k < n; k++) {
            keys[k] = sx[byStartX[k]];
        }
        for (int i = 0; i < n; i++) {
            double tol = TOLERANCE * (1.0 + Math.abs(ex[i]) + Math.abs(ey[i]));
            for (int k = lowerBound(keys, ex[i] - tol); k < n && keys[k] <= ex[i] + tol; k++) {
                int j = byStartX[k];
                if (j != i && Math.abs(sy[j] - ey[i]) <= tol && turnsTowardsSolidOrStraight(sx, sy, ex, ey, i, j)) {
                    flags[i] |= END;
                    flags[j] |= START;
                }
            }
        }
        return flags;
    }

    private static boolean turnsTowardsSolidOrStraight(double[] sx, double[] sy, double[] ex, double[] ey, int i,
            int j) {
        double ax = ex[i] - sx[i];
        double ay = ey[i] - sy[i];
        double bx = ex[j] - sx[j];
        double by = ey[j] - sy[j];
        double cross = ax * by - ay * bx;
        return cross >= -TOLERANCE * Math.sqrt((ax * ax + ay * ay) * (bx * bx + by * by));
    }

    private static int lowerBound(double[] keys, double value) {
        int lo = 0;
        int hi = keys.length;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (keys[mid] < value) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }
}
