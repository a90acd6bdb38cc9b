package crappy.geometry;

import crappy.math.Transform;
import crappy.math.Vec2;

/** A two-way wall from {@code start} to {@code end} (body-local): solid from both sides, zero thickness. */
public record LineShape(Vec2 start, Vec2 end) implements Shape {
    public LineShape {
        ShapeChecks.finitePoint("line start", start);
        ShapeChecks.finitePoint("line end", end);
        ShapeChecks.distinct("line start", start, "line end", end);
    }

    @Override
    public Aabb bounds(Transform bodyTransform) {
        Vec2 a = bodyTransform.apply(start);
        Vec2 b = bodyTransform.apply(end);
        return new Aabb(Math.min(a.x(), b.x()), Math.min(a.y(), b.y()), Math.max(a.x(), b.x()), Math.max(a.y(), b.y()));
    }

    /** Lines are walls, not matter: mass and inertia 0, centroid at the midpoint. */
    @Override
    public MassProperties massProperties(double density) {
        return MassProperties.ofWall(start, end, density);
    }

    @Override
    public String kind() {
        return "line";
    }
}
