package crappy.collision;

import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.Transform;
import crappy.math.Vec2;

/**
 * A mutable rigid transform in primitives (origin position, cosine and sine of the angle), so the
 * collision stages can place shapes every iteration without allocating. Values, not identity,
 * matter: the world keeps one per body and overwrites it each iteration.
 *
 * <p>It also keeps its shape's world polygon (vertices and normals placed at this pose), made on
 * first use and dropped by {@link #set}: a body in several pairs is placed once per iteration, not
 * once per pair, and a static body once for good. Placing is a pure function of the shape and the
 * four pose values, so a kept polygon is exactly the one a fresh placement would make.
 */
public final class Pose {
    double x;
    double y;
    double cos = 1.0;
    double sin;
    /** The shape {@link #placed} was made for at the current values; null when there is none. */
    private Shape placedShape;
    private WorldPolygon placed;

    public Pose set(double originX, double originY, double cosine, double sine) {
        x = originX;
        y = originY;
        cos = cosine;
        sin = sine;
        placedShape = null;
        return this;
    }

    /** {@code p} placed at this pose (kept until the next {@link #set}); callers must not change it. */
    WorldPolygon polygon(PolygonShape p) {
        if (placedShape != p) {
            keep(p).set(p, this);
        }
        return placed;
    }

    /**
     * The segment shape {@code s} from {@code start} to {@code end} placed at this pose, with its
     * smooth-end flags set to {@code smoothEnds} (the one field callers set per use).
     */
    WorldPolygon segment(Shape s, Vec2 start, Vec2 end, int smoothEnds) {
        if (placedShape != s) {
            keep(s).setSegment(start, end, this);
        }
        placed.smoothEnds = smoothEnds;
        return placed;
    }

    /**
     * Makes room now for placing {@code s} at this pose, so that the first contact of its body
     * (for a static edge, possibly hours into a run) does not allocate: the polygon's arrays, sized
     * for its vertices (two for a segment; nothing for a circle, which is never placed).
     */
    public void reserve(Shape s) {
        if (s instanceof CircleShape) {
            return;
        }
        if (placed == null) {
            placed = new WorldPolygon();
        }
        placed.reserve(s instanceof PolygonShape p ? p.vertexCount() : 2);
    }

    private WorldPolygon keep(Shape s) {
        if (placed == null) {
            placed = new WorldPolygon();
        }
        placedShape = s;
        return placed;
    }

    public Pose set(Transform t) {
        return set(t.position().x(), t.position().y(), t.rotation().cos(), t.rotation().sin());
    }

    /** World x of the body-local point (lx, ly) at this pose. */
    public double worldX(double lx, double ly) {
        return cos * lx - sin * ly + x;
    }

    /** World y of the body-local point (lx, ly) at this pose. */
    public double worldY(double lx, double ly) {
        return sin * lx + cos * ly + y;
    }
}
