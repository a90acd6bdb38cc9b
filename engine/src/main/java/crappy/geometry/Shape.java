package crappy.geometry;

import crappy.math.Transform;

/**
 * A collision shape in its body's local coordinates. Shapes are immutable values; a body places
 * one in the world through its {@link Transform}.
 */
public sealed interface Shape permits CircleShape, EdgeShape, LineShape, PolygonShape {
    /** World-space bounds of this shape for a body at {@code bodyTransform}. */
    Aabb bounds(Transform bodyTransform);

    /** Mass, centroid and inertia about the body origin at {@code density}; edges and lines have mass 0. */
    MassProperties massProperties(double density);

    /** "circle", "edge", "line" or "polygon". */
    String kind();
}
