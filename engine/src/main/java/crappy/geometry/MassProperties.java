package crappy.geometry;

import crappy.math.Vec2;

/**
 * Mass, centroid (body-local) and moment of inertia about the body origin of a shape at some
 * density. Inertia is about the origin because that is where shapes are defined; a body that
 * rotates about its centre of mass wants {@link #inertiaAboutCentroid()}.
 */
public record MassProperties(double mass, Vec2 centroid, double inertiaAboutOrigin) {
    public MassProperties {
        ShapeChecks.nonNegative("mass", mass);
        ShapeChecks.finitePoint("centroid", centroid);
        ShapeChecks.nonNegative("inertiaAboutOrigin", inertiaAboutOrigin);
    }

    /**
     * A wall's (edge or line) from {@code start} to {@code end}: walls are not matter, so mass and
     * inertia are 0 at any valid density; the centroid is the midpoint.
     */
    static MassProperties ofWall(Vec2 start, Vec2 end, double density) {
        ShapeChecks.density(density);
        return new MassProperties(0.0, start.plus(end).times(0.5), 0.0);
    }

    /**
     * Parallel axis theorem: I_centroid = I_origin - m·|c|². Clamped at 0 because for a point-like
     * shape far from its origin the subtraction can round a few ulps below zero.
     */
    public double inertiaAboutCentroid() {
        return Math.max(0.0, inertiaAboutOrigin - mass * centroid.lengthSquared());
    }
}
