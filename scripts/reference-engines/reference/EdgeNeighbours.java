package reference;

import crappy.dynamics.BodyDef;
import crappy.geometry.EdgeShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import java.util.List;

/**
 * For each edge body of a scene, the far ends of the edges joined to it: the start of the edge that
 * ends where this one starts, and the end of the edge that starts where this one ends (points
 * within 1e-9 of the coordinates' size, in world space), in this body's local frame.
 *
 * <p>CRAPPY smooths such joints itself (crappy.collision.SmoothEnds), so a body sliding along a
 * chain of edges does not catch on a seam. The reference engines need to be told: JBox2D through an
 * edge's ghost vertices (v0, v3), dyn4j through a Link's previous and next links. Both apply their
 * smoothing at every joint; CRAPPY keeps the end circles where the outline turns away from its solid
 * side (a ridge), which only matters for a body touching exactly that point.
 */
final class EdgeNeighbours {
    private static final double TOLERANCE = 1e-9;
    private final Vec2[] before;
    private final Vec2[] after;

    /** Finds the joints among the edge bodies of {@code defs}; the first match in creation order wins. */
    EdgeNeighbours(List<BodyDef> defs) {
        int n = defs.size();
        Vec2[] starts = new Vec2[n];
        Vec2[] ends = new Vec2[n];
        for (int i = 0; i < n; i++) {
            if (defs.get(i).shape() instanceof EdgeShape e) {
                starts[i] = toWorld(defs.get(i), e.start());
                ends[i] = toWorld(defs.get(i), e.end());
            }
        }
        before = new Vec2[n];
        after = new Vec2[n];
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n && starts[i] != null; j++) {
                if (j == i || starts[j] == null) {
                    continue;
                }
                if (before[i] == null && coincide(ends[j], starts[i])) {
                    before[i] = toLocal(defs.get(i), starts[j]);
                }
                if (after[i] == null && coincide(starts[j], ends[i])) {
                    after[i] = toLocal(defs.get(i), ends[j]);
                }
            }
        }
    }

    /** The ghost vertex before body i's edge start (local), or null if nothing joins there. */
    Vec2 before(int i) {
        return before[i];
    }

    /** The ghost vertex after body i's edge end (local), or null if nothing joins there. */
    Vec2 after(int i) {
        return after[i];
    }

    private static boolean coincide(Vec2 p, Vec2 q) {
        double scale = 1.0 + Math.max(Math.max(Math.abs(p.x()), Math.abs(p.y())), Math.max(Math.abs(q.x()), Math.abs(q.y())));
        return Math.abs(p.x() - q.x()) <= TOLERANCE * scale && Math.abs(p.y() - q.y()) <= TOLERANCE * scale;
    }

    private static Vec2 toWorld(BodyDef def, Vec2 local) {
        double c = DMath.cos(def.angle());
        double s = DMath.sin(def.angle());
        return new Vec2(def.position().x() + c * local.x() - s * local.y(),
                def.position().y() + s * local.x() + c * local.y());
    }

    private static Vec2 toLocal(BodyDef def, Vec2 world) {
        double c = DMath.cos(def.angle());
        double s = DMath.sin(def.angle());
        double dx = world.x() - def.position().x();
        double dy = world.y() - def.position().y();
        return new Vec2(c * dx + s * dy, -s * dx + c * dy);
    }
}
