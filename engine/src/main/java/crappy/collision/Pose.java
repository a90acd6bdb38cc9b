package crappy.collision;

import crappy.math.Transform;

/**
 * A mutable rigid transform in primitives (origin position, cosine and sine of the angle), so the
 * collision stages can place shapes every iteration without allocating. Values, not identity,
 * matter: the world keeps one per body and overwrites it each iteration.
 */
public final class Pose {
    double x;
    double y;
    double cos = 1.0;
    double sin;

    public Pose set(double originX, double originY, double cosine, double sine) {
        x = originX;
        y = originY;
        cos = cosine;
        sin = sine;
        return this;
    }

    public Pose set(Transform t) {
        return set(t.position().x(), t.position().y(), t.rotation().cos(), t.rotation().sin());
    }

    double worldX(double lx, double ly) {
        return cos * lx - sin * ly + x;
    }

    double worldY(double lx, double ly) {
        return sin * lx + cos * ly + y;
    }
}
