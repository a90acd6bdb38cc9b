package crappy.geometry;

import crappy.math.Transform;
import crappy.math.Vec2;

/**
 * A one-way wall from {@code start} to {@code end} (body-local). Its solid face looks along
 * {@link #normal()}, the direction rotated 90° anticlockwise from start to end, so a floor drawn
 * left to right faces up. It pushes out anything up to {@code depth} behind the face; its ends are
 * rounded by radius-0 end circles, so a body sliding off an end meets a point, not a sharp lip.
 */
public record EdgeShape(Vec2 start, Vec2 end, double depth) implements Shape {
    public EdgeShape {
        ShapeChecks.finitePoint("edge start", start);
        ShapeChecks.finitePoint("edge end", end);
        ShapeChecks.distinct("edge start", start, "edge end", end);
        ShapeChecks.nonNegative("edge depth", depth);
    }

    /** Unit normal of the solid face, in body-local coordinates. */
    public Vec2 normal() {
        return end.minus(start).perp().normalized();
    }

    /** Bounds of the segment and of the region {@code depth} behind it. */
    @Override
    public Aabb bounds(Transform bodyTransform) {
        Vec2 a = bodyTransform.apply(start);
        Vec2 b = bodyTransform.apply(end);
        Vec2 back = bodyTransform.rotation().apply(normal()).times(-depth);
        double minX = Math.min(Math.min(a.x(), b.x()), Math.min(a.x(), b.x()) + back.x());
        double maxX = Math.max(Math.max(a.x(), b.x()), Math.max(a.x(), b.x()) + back.x());
        double minY = Math.min(Math.min(a.y(), b.y()), Math.min(a.y(), b.y()) + back.y());
        double maxY = Math.max(Math.max(a.y(), b.y()), Math.max(a.y(), b.y()) + back.y());
        return new Aabb(minX, minY, maxX, maxY);
    }

    /** Edges are walls, not matter: mass and inertia 0, centroid at the midpoint. */
    @Override
    public MassProperties massProperties(double density) {
        return MassProperties.ofWall(start, end, density);
    }

    @Override
    public String kind() {
        return "edge";
    }
}
