package crappy.world;

import crappy.dynamics.BodyType;
import crappy.geometry.Aabb;
import crappy.geometry.Shape;
import crappy.math.Rot;
import crappy.math.Transform;
import crappy.math.Vec2;

/**
 * One body as it was at the end of an update: an immutable copy, safe to read on any thread.
 *
 * @param x world x of the body origin
 * @param y world y of the body origin
 * @param cos cosine of {@code angle}, as the engine holds it
 * @param sin sine of {@code angle}
 * @param centerX world x of the centre of mass
 * @param centerY world y of the centre of mass
 * @param asleep whether the body was asleep ({@link crappy.dynamics.SleepSettings})
 */
public record BodySnapshot(int id, BodyType type, Shape shape, double x, double y, double angle, double cos,
        double sin, double vx, double vy, double w, double centerX, double centerY, int tags, int canCollideWith,
        boolean intangible, boolean positionFrozen, boolean rotationFrozen, boolean asleep) {

    public Transform transform() {
        return new Transform(new Vec2(x, y), new Rot(cos, sin));
    }

    public Vec2 position() {
        return new Vec2(x, y);
    }

    public Vec2 velocity() {
        return new Vec2(vx, vy);
    }

    public Vec2 centerOfMass() {
        return new Vec2(centerX, centerY);
    }

    /** World bounds of the shape at this snapshot's transform. */
    public Aabb bounds() {
        return shape.bounds(transform());
    }
}
