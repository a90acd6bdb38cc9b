package crappy.math;

/**
 * An immutable 2D vector. Every operation returns a new value; nothing mutates. Hot loops that
 * must not allocate work on primitive fields instead (see STYLE.md), not on pooled vectors.
 */
public record Vec2(double x, double y) {
    public static final Vec2 ZERO = new Vec2(0.0, 0.0);
    public static final Vec2 UNIT_X = new Vec2(1.0, 0.0);
    public static final Vec2 UNIT_Y = new Vec2(0.0, 1.0);

    public static Vec2 of(double x, double y) {
        return new Vec2(x, y);
    }

    /** The unit vector at {@code angle} radians anticlockwise from +x. */
    public static Vec2 fromAngle(double angle) {
        return new Vec2(DMath.cos(angle), DMath.sin(angle));
    }

    public Vec2 plus(Vec2 o) {
        return new Vec2(x + o.x, y + o.y);
    }

    public Vec2 plus(double dx, double dy) {
        return new Vec2(x + dx, y + dy);
    }

    public Vec2 minus(Vec2 o) {
        return new Vec2(x - o.x, y - o.y);
    }

    public Vec2 times(double s) {
        return new Vec2(x * s, y * s);
    }

    public Vec2 negate() {
        return new Vec2(-x, -y);
    }

    public double dot(Vec2 o) {
        return x * o.x + y * o.y;
    }

    /** The z component of the 3D cross product (this × o). */
    public double cross(Vec2 o) {
        return x * o.y - y * o.x;
    }

    /** ω × r for an angular velocity ω (scalar, z axis) and this vector r: (-ω·y, ω·x). */
    public Vec2 crossScalarLeft(double w) {
        return new Vec2(-w * y, w * x);
    }

    /** This vector rotated 90° anticlockwise. */
    public Vec2 perp() {
        return new Vec2(-y, x);
    }

    /** This vector rotated 90° clockwise. */
    public Vec2 perpClockwise() {
        return new Vec2(y, -x);
    }

    public double lengthSquared() {
        return x * x + y * y;
    }

    public double length() {
        return Math.sqrt(x * x + y * y);
    }

    public double distance(Vec2 o) {
        double dx = x - o.x;
        double dy = y - o.y;
        return Math.sqrt(dx * dx + dy * dy);
    }

    /** This vector scaled to length 1; throws for the zero vector rather than returning NaN. */
    public Vec2 normalized() {
        double len = length();
        if (!(len > 0.0) || !Double.isFinite(len)) {
            throw new ArithmeticException("cannot normalize vector " + this);
        }
        return new Vec2(x / len, y / len);
    }

    public boolean isFinite() {
        return Double.isFinite(x) && Double.isFinite(y);
    }

    /** True when both components have identical bits (unlike {@code equals}, -0.0 != 0.0 here too). */
    public boolean bitEquals(Vec2 o) {
        return Double.doubleToRawLongBits(x) == Double.doubleToRawLongBits(o.x)
                && Double.doubleToRawLongBits(y) == Double.doubleToRawLongBits(o.y);
    }
}
