package crappy.dynamics;

import crappy.geometry.Shape;
import crappy.math.Transform;
import crappy.math.Vec2;

/**
 * A read-only view of a body, handed to callbacks and renderers: it can be read but offers no way
 * to change the body. Values are live (they follow the body), not a copy.
 */
public interface BodyView {
    int id();

    BodyType type();

    Shape shape();

    /** Where the body's origin (what its shape is defined relative to) is, and how it is turned. */
    Transform transform();

    /** World position of the body origin. */
    Vec2 position();

    /** Orientation in radians, anticlockwise; not wrapped. */
    double angle();

    /** World position of the centre of mass. */
    Vec2 centerOfMass();

    /** Velocity of the centre of mass. */
    Vec2 velocity();

    /** Angular velocity in rad/s, anticlockwise positive. */
    double angularVelocity();

    double mass();

    /** Moment of inertia about the centre of mass. */
    double inertia();

    int tags();

    /** Tag mask of what this body may collide with; negative means anything. */
    int canCollideWith();

    boolean isIntangible();

    boolean isPositionFrozen();

    boolean isRotationFrozen();

    Object userData();
}
