package crappy.geometry;

import crappy.math.DMath;
import crappy.math.Transform;
import crappy.math.Vec2;

/** A solid disc of {@code radius} about {@code center} (body-local). */
public record CircleShape(Vec2 center, double radius) implements Shape {
    public CircleShape {
        ShapeChecks.finitePoint("circle center", center);
        ShapeChecks.positive("circle radius", radius);
    }

    /** A circle centred on the body origin. */
    public static CircleShape of(double radius) {
        return new CircleShape(Vec2.ZERO, radius);
    }

    @Override
    public Aabb bounds(Transform bodyTransform) {
        Vec2 c = bodyTransform.apply(center);
        return Aabb.around(c, radius, radius);
    }

    /** m = ρπr²; I_centroid = m·r²/2 (solid disc), shifted to the origin by m·|c|². */
    @Override
    public MassProperties massProperties(double density) {
        double mass = ShapeChecks.density(density) * DMath.PI * radius * radius;
        double inertia = 0.5 * mass * radius * radius + mass * center.lengthSquared();
        return new MassProperties(mass, center, inertia);
    }

    @Override
    public String kind() {
        return "circle";
    }
}
