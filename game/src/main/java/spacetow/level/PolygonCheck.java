package spacetow.level;

import crappy.math.DMath;
import crappy.math.Vec2;
import java.util.List;

/**
 * Checks that a vertex list is a simple convex polygon, so a mistake in a file is reported with its
 * location instead of surfacing later in the engine. Convex means every turn goes the same way
 * (non-zero cross products of one sign) and the outline winds round exactly once (total turning
 * ±2π), which excludes star shapes whose turns all agree.
 */
final class PolygonCheck {
    /** Lengths and cross products below this (in world units) count as zero. */
    private static final double EPSILON = 1e-9;

    private PolygonCheck() {
    }

    /** The problem with {@code v} ("is concave at vertex 3"), or null when it is a valid polygon. */
    static String problem(List<Vec2> v) {
        int n = v.size();
        if (n < 3) {
            return "has " + n + " vertices, needs at least 3";
        }
        for (int i = 0; i < n; i++) {
            if (v.get(i).distance(v.get((i + 1) % n)) <= EPSILON) {
                return "has coincident vertices " + i + " and " + ((i + 1) % n);
            }
        }
        int sign = 0;
        double turning = 0.0;
        for (int i = 0; i < n; i++) {
            Vec2 in = v.get((i + 1) % n).minus(v.get(i));
            Vec2 out = v.get((i + 2) % n).minus(v.get((i + 1) % n));
            double cross = in.cross(out);
            int vertex = (i + 1) % n;
            if (Math.abs(cross) <= EPSILON * in.length() * out.length()) {
                return "has collinear vertices around vertex " + vertex + ", expected a strict turn at each vertex";
            }
            int s = cross > 0 ? 1 : -1;
            if (sign != 0 && s != sign) {
                return "is concave at vertex " + vertex + ", expected a convex polygon (split it into convex parts)";
            }
            sign = s;
            turning += DMath.atan2(cross, in.dot(out));
        }
        if (Math.abs(Math.abs(turning) - DMath.TWO_PI) > 1e-6) {
            return "crosses itself (its outline winds round more than once), expected a simple convex polygon";
        }
        return null;
    }
}
