package crappy.math;

/** A rigid transform: rotate by {@code rotation}, then translate by {@code position}. */
public record Transform(Vec2 position, Rot rotation) {
    public static final Transform IDENTITY = new Transform(Vec2.ZERO, Rot.IDENTITY);

    public static Transform of(double x, double y, double angle) {
        return new Transform(new Vec2(x, y), Rot.of(angle));
    }

    /** Local point to world point. */
    public Vec2 apply(Vec2 local) {
        return rotation.apply(local).plus(position);
    }

    /** World point to local point. */
    public Vec2 applyInverse(Vec2 world) {
        return rotation.applyInverse(world.minus(position));
    }
}
