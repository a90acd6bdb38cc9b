package crappy.math;

/**
 * A rotation held as its cosine and sine (as Box2D's b2Rot): angles wrap
 * naturally and rotating a vector needs no trigonometry.
 */
public record Rot(double cos, double sin) {
    public static final Rot IDENTITY = new Rot(1.0, 0.0);

    /** The rotation by {@code angle} radians anticlockwise. */
    public static Rot of(double angle) {
        return new Rot(DMath.cos(angle), DMath.sin(angle));
    }

    /** The angle in (-π, π]. */
    public double angle() {
        return DMath.atan2(sin, cos);
    }

    public Vec2 apply(Vec2 v) {
        return new Vec2(cos * v.x() - sin * v.y(), sin * v.x() + cos * v.y());
    }

    public Vec2 applyInverse(Vec2 v) {
        return new Vec2(cos * v.x() + sin * v.y(), -sin * v.x() + cos * v.y());
    }

    /** This rotation followed by {@code other}: the rotation by the sum of both angles. */
    public Rot then(Rot other) {
        return new Rot(other.cos * cos - other.sin * sin, other.sin * cos + other.cos * sin);
    }

    public Rot inverse() {
        return new Rot(cos, -sin);
    }

    /** The unit vector this rotation maps +x to. */
    public Vec2 xAxis() {
        return new Vec2(cos, sin);
    }

    /** The unit vector this rotation maps +y to ("up" for a body). */
    public Vec2 yAxis() {
        return new Vec2(-sin, cos);
    }
}
