package spacetow.level;

import crappy.math.Vec2;
import java.util.Map;
import spacetow.input.Echo;

/**
 * Reads one body of a scene or level file ({@code docs/scene-format.md#body}): its kind, pose,
 * velocities, shape, material, collision layers and, for a kinematic body, its script. Every
 * value is checked against what the engine needs of a body of that kind (a moving body has an
 * area and a positive density, and its mass, inertia and energy are finite).
 */
final class BodyReader {
    /** The engine's defaults, so that a scene file means the same as the equivalent code. */
    static final double DEFAULT_FRICTION = 0.3;
    static final double DEFAULT_RESTITUTION = 0.5;

    /** Made once: {@code values()} makes a new array each time, and a scene may have a million bodies. */
    private static final BodyKind[] KINDS = BodyKind.values();

    private BodyReader() {
    }

    /** One body; a named body is also entered in {@code byName}, whose names must be unique. */
    static BodyDef body(Fields f, Map<String, BodyDef> byName) {
        String name = f.string("name", null);
        if (name != null && byName.containsKey(name)) {
            throw f.fail("name", f.pathOf("name") + " " + Echo.quote(name) + " is used by an earlier body, expected unique names");
        }
        BodyKind type = bodyKind(f);
        Vec2 position = f.vec("position", Vec2.ZERO);
        double angle = f.number("angle", 0.0);
        Vec2 velocity = f.vec("velocity", Vec2.ZERO);
        double angularVelocity = f.number("angularVelocity", 0.0);
        ShapeDef shape = ShapeReader.one(f.object("shape"));
        double density = f.number("density", 1.0, Bound.nonNegative());
        // Moving bodies divide by their mass and inertia, so they need an area and a positive density.
        boolean moving = type != BodyKind.STATIC;
        String typeName = type.fileName();
        if (moving && !(shape instanceof ShapeDef.Circle || shape instanceof ShapeDef.Polygon)) {
            throw f.fail("shape", f.pathOf("shape") + " of a " + typeName + " body must have an area"
                    + " (circle, polygon or box) but was " + shape.kind());
        }
        if (moving && density <= 0.0) {
            throw f.fail("density", f.pathOf("density") + " of a " + typeName + " body must be > 0 but was "
                    + f.written("density"));
        }
        if (moving) {
            DerivedQuantities.check(f, shape, density, velocity, angularVelocity);
        }
        double friction = f.number("friction", DEFAULT_FRICTION, Bound.nonNegative());
        double restitution = f.number("restitution", DEFAULT_RESTITUTION, Bound.unit());
        int tags = f.integer("tags", 0, Integer.MIN_VALUE, Integer.MAX_VALUE);
        int canCollideWith = f.integer("canCollideWith", -1, Integer.MIN_VALUE, Integer.MAX_VALUE);
        boolean intangible = f.bool("intangible", false);
        boolean frozenPosition = f.bool("frozenPosition", false);
        boolean frozenRotation = f.bool("frozenRotation", false);
        double mass = f.number("mass", Double.NaN, Bound.positive());
        double inertia = f.number("inertia", Double.NaN, Bound.positive());
        if (!moving && (!Double.isNaN(mass) || !Double.isNaN(inertia))) {
            throw f.fail(Double.isNaN(mass) ? "inertia" : "mass", f.path() + " is static, so it cannot have a mass or inertia");
        }
        ScriptDef script = null;
        if (f.has("script")) {
            if (type != BodyKind.KINEMATIC) {
                throw f.fail("script", f.pathOf("script") + " is only for kinematic bodies but " + f.path() + " is " + typeName);
            }
            script = ScriptReader.script(f.object("script"));
        }
        if (type == BodyKind.STATIC && (velocity.x() != 0.0 || velocity.y() != 0.0 || angularVelocity != 0.0)) {
            throw f.fail(velocity.x() != 0.0 || velocity.y() != 0.0 ? "velocity" : "angularVelocity",
                    f.path() + " is static, so it cannot have a velocity or angularVelocity");
        }
        BodyDef body = new BodyDef(name, type, position, angle, velocity, angularVelocity, shape, density, friction,
                restitution, tags, canCollideWith, intangible, frozenPosition, frozenRotation, mass, inertia, script);
        f.finish();
        if (name != null) {
            byName.put(name, body);
        }
        return body;
    }

    private static BodyKind bodyKind(Fields f) {
        String type = f.string("type");
        for (BodyKind kind : KINDS) {
            if (kind.fileName().equals(type)) {
                return kind;
            }
        }
        throw f.fail("type", f.pathOf("type") + " must be one of static, dynamic, kinematic but was " + Echo.quote(type));
    }
}
