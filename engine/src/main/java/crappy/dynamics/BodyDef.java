package crappy.dynamics;

import crappy.geometry.MassProperties;
import crappy.geometry.Shape;
import crappy.math.Vec2;
import java.util.Locale;

/**
 * Everything needed to create a body, validated on construction: a definition that exists is one
 * the engine can simulate. Start from {@link #of(BodyType, Shape)} (or {@link #dynamic},
 * {@link #staticBody}, {@link #kinematic}) and refine with the {@code with…} methods.
 *
 * @param position world position of the body origin (what the shape is defined relative to)
 * @param angle orientation in radians, anticlockwise
 * @param velocity initial velocity of the centre of mass
 * @param density mass per unit area; dynamic and kinematic bodies need a shape of positive mass
 * @param tags tag bits of this body
 * @param canCollideWith tag mask of what this body may collide with; negative means anything
 * @param restitution bounciness in [0, 1] for the contact solver
 * @param friction Coulomb friction coefficient, >= 0, for the contact solver
 * @param mass mass that replaces the shape's at {@code density}, or NaN to take the shape's
 * @param inertia moment of inertia about the centre of mass that replaces the shape's, or NaN: the
 *     shape's, scaled by the mass override when there is one (the same shape of uniform density)
 * @param script the scripted motion of a kinematic body, or null
 */
public record BodyDef(BodyType type, Shape shape, Vec2 position, double angle, Vec2 velocity,
        double angularVelocity, double density, int tags, int canCollideWith, boolean intangible,
        boolean positionFrozen, boolean rotationFrozen, double restitution, double friction,
        Object userData, BodyCallbacks callbacks, double mass, double inertia, KinematicScript script) {

    public static final double DEFAULT_DENSITY = 1.0;
    public static final double DEFAULT_RESTITUTION = 0.5;
    public static final double DEFAULT_FRICTION = 0.3;

    public BodyDef {
        Checks.notNull("body type", type);
        Checks.notNull("body shape", shape);
        Checks.finite("body position", position);
        Checks.finite("body angle", angle);
        Checks.finite("body velocity", velocity);
        Checks.finite("body angularVelocity", angularVelocity);
        Checks.nonNegative("body density", density);
        if (!(restitution >= 0.0 && restitution <= 1.0)) {
            throw new IllegalArgumentException("body restitution must be in [0, 1] but was " + restitution);
        }
        Checks.nonNegative("body friction", friction);
        Checks.notNull("body callbacks", callbacks);
        if (type == BodyType.STATIC && (velocity.x() != 0.0 || velocity.y() != 0.0 || angularVelocity != 0.0)) {
            throw new IllegalArgumentException("a static body cannot move but its velocity was " + velocity
                    + " and its angularVelocity " + angularVelocity);
        }
        checkOverride("mass", mass);
        checkOverride("inertia", inertia);
        if (script != null && type != BodyType.KINEMATIC) {
            throw new IllegalArgumentException("only a kinematic body can follow a script but this body is "
                    + type.name().toLowerCase(Locale.ROOT));
        }
        if (type != BodyType.STATIC) {
            checkMovable(type, shape, density, mass, inertia);
        }
    }

    private static void checkOverride(String field, double value) {
        if (!Double.isNaN(value) && !(value > 0.0 && value < Double.POSITIVE_INFINITY)) {
            throw new IllegalArgumentException("body " + field + " must be finite and > 0 (or NaN for the shape's) but was "
                    + value);
        }
    }

    /** The mass a body of this definition has: the override, else the shape's at the density. */
    public double bodyMass() {
        return massOf(shape.massProperties(density), mass);
    }

    /** Its moment of inertia about the centre of mass: the override, else the shape's, scaled by a mass override. */
    public double bodyInertia() {
        return inertiaOf(shape.massProperties(density), mass, inertia);
    }

    private static double massOf(MassProperties mp, double mass) {
        return Double.isNaN(mass) ? mp.mass() : mass;
    }

    private static double inertiaOf(MassProperties mp, double mass, double inertia) {
        if (!Double.isNaN(inertia)) {
            return inertia;
        }
        return Double.isNaN(mass) ? mp.inertiaAboutCentroid() : mp.inertiaAboutCentroid() * (mass / mp.mass());
    }

    /** Moving bodies divide by mass and inertia, so both must be positive. */
    private static void checkMovable(BodyType type, Shape shape, double density, double mass, double inertia) {
        MassProperties mp = shape.massProperties(density);
        String name = type.name().toLowerCase(Locale.ROOT);
        double m = massOf(mp, mass);
        if (!(m > 0.0)) {
            throw new IllegalArgumentException("a " + name + " body needs mass > 0 but its " + shape.kind()
                    + " shape at density " + density + " has mass " + m);
        }
        double i = inertiaOf(mp, mass, inertia);
        if (!(i > 0.0)) {
            throw new IllegalArgumentException("a " + name + " body needs inertia > 0 but its " + shape.kind()
                    + " shape at density " + density + " has inertia " + i);
        }
    }

    /** A body of {@code type} at the origin, at rest, density 1, colliding with anything. */
    public static BodyDef of(BodyType type, Shape shape) {
        return new BodyDef(type, shape, Vec2.ZERO, 0.0, Vec2.ZERO, 0.0, DEFAULT_DENSITY, 0, -1, false, false,
                false, DEFAULT_RESTITUTION, DEFAULT_FRICTION, null, BodyCallbacks.NONE, Double.NaN, Double.NaN, null);
    }

    public static BodyDef dynamic(Shape shape) {
        return of(BodyType.DYNAMIC, shape);
    }

    public static BodyDef staticBody(Shape shape) {
        return of(BodyType.STATIC, shape);
    }

    public static BodyDef kinematic(Shape shape) {
        return of(BodyType.KINEMATIC, shape);
    }

    public BodyDef withPosition(double x, double y) {
        return new BodyDef(type, shape, new Vec2(x, y), angle, velocity, angularVelocity, density, tags,
                canCollideWith, intangible, positionFrozen, rotationFrozen, restitution, friction, userData, callbacks,
                mass, inertia, script);
    }

    public BodyDef withAngle(double newAngle) {
        return new BodyDef(type, shape, position, newAngle, velocity, angularVelocity, density, tags,
                canCollideWith, intangible, positionFrozen, rotationFrozen, restitution, friction, userData, callbacks,
                mass, inertia, script);
    }

    public BodyDef withVelocity(double vx, double vy) {
        return new BodyDef(type, shape, position, angle, new Vec2(vx, vy), angularVelocity, density, tags,
                canCollideWith, intangible, positionFrozen, rotationFrozen, restitution, friction, userData, callbacks,
                mass, inertia, script);
    }

    public BodyDef withAngularVelocity(double w) {
        return new BodyDef(type, shape, position, angle, velocity, w, density, tags,
                canCollideWith, intangible, positionFrozen, rotationFrozen, restitution, friction, userData, callbacks,
                mass, inertia, script);
    }

    public BodyDef withDensity(double newDensity) {
        return new BodyDef(type, shape, position, angle, velocity, angularVelocity, newDensity, tags,
                canCollideWith, intangible, positionFrozen, rotationFrozen, restitution, friction, userData, callbacks,
                mass, inertia, script);
    }

    public BodyDef withTags(int newTags, int newCanCollideWith) {
        return new BodyDef(type, shape, position, angle, velocity, angularVelocity, density, newTags,
                newCanCollideWith, intangible, positionFrozen, rotationFrozen, restitution, friction, userData, callbacks,
                mass, inertia, script);
    }

    public BodyDef withIntangible(boolean value) {
        return new BodyDef(type, shape, position, angle, velocity, angularVelocity, density, tags,
                canCollideWith, value, positionFrozen, rotationFrozen, restitution, friction, userData, callbacks,
                mass, inertia, script);
    }

    public BodyDef withFrozen(boolean position, boolean rotation) {
        return new BodyDef(type, shape, this.position, angle, velocity, angularVelocity, density, tags,
                canCollideWith, intangible, position, rotation, restitution, friction, userData, callbacks,
                mass, inertia, script);
    }

    public BodyDef withMaterial(double newRestitution, double newFriction) {
        return new BodyDef(type, shape, position, angle, velocity, angularVelocity, density, tags,
                canCollideWith, intangible, positionFrozen, rotationFrozen, newRestitution, newFriction, userData,
                callbacks, mass, inertia, script);
    }

    public BodyDef withUserData(Object data) {
        return new BodyDef(type, shape, position, angle, velocity, angularVelocity, density, tags,
                canCollideWith, intangible, positionFrozen, rotationFrozen, restitution, friction, data, callbacks, mass, inertia, script);
    }

    public BodyDef withCallbacks(BodyCallbacks newCallbacks) {
        return new BodyDef(type, shape, position, angle, velocity, angularVelocity, density, tags,
                canCollideWith, intangible, positionFrozen, rotationFrozen, restitution, friction, userData,
                newCallbacks, mass, inertia, script);
    }

    /** Mass and inertia overrides (NaN keeps the shape's); see the record's parameters. */
    public BodyDef withMass(double newMass, double newInertia) {
        return new BodyDef(type, shape, position, angle, velocity, angularVelocity, density, tags,
                canCollideWith, intangible, positionFrozen, rotationFrozen, restitution, friction, userData, callbacks,
                newMass, newInertia, script);
    }

    /** A kinematic body's scripted motion (null for none). */
    public BodyDef withScript(KinematicScript newScript) {
        return new BodyDef(type, shape, position, angle, velocity, angularVelocity, density, tags,
                canCollideWith, intangible, positionFrozen, rotationFrozen, restitution, friction, userData, callbacks,
                mass, inertia, newScript);
    }
}
