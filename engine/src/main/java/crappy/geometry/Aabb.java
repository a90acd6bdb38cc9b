package crappy.geometry;

import crappy.math.Vec2;

/** An axis-aligned bounding box, {@code min <= max} component-wise. */
public record Aabb(double minX, double minY, double maxX, double maxY) {
    public Aabb {
        if (!(minX <= maxX) || !(minY <= maxY)) {
            throw new IllegalArgumentException("Aabb min must be <= max but was min=(" + minX + ", " + minY
                    + ") max=(" + maxX + ", " + maxY + ")");
        }
    }

    public static Aabb around(Vec2 center, double halfWidth, double halfHeight) {
        return new Aabb(center.x() - halfWidth, center.y() - halfHeight, center.x() + halfWidth, center.y() + halfHeight);
    }

    /** True when the boxes overlap or touch (closed intervals: touching counts, so no contact is missed). */
    public boolean overlaps(Aabb o) {
        return minX <= o.maxX && o.minX <= maxX && minY <= o.maxY && o.minY <= maxY;
    }

    public boolean contains(Vec2 p) {
        return p.x() >= minX && p.x() <= maxX && p.y() >= minY && p.y() <= maxY;
    }

    public Aabb union(Aabb o) {
        return new Aabb(Math.min(minX, o.minX), Math.min(minY, o.minY), Math.max(maxX, o.maxX), Math.max(maxY, o.maxY));
    }

    public Aabb expand(double margin) {
        return new Aabb(minX - margin, minY - margin, maxX + margin, maxY + margin);
    }

    public double width() {
        return maxX - minX;
    }

    public double height() {
        return maxY - minY;
    }

    public Vec2 center() {
        return new Vec2(0.5 * (minX + maxX), 0.5 * (minY + maxY));
    }
}
