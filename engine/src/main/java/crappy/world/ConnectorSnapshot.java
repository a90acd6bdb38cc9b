package crappy.world;

import crappy.math.Vec2;

/**
 * One connector as it was at the end of an update: an immutable copy.
 *
 * @param length anchor distance at the last force evaluation
 * @param tension tension at the last force evaluation (positive pulls the bodies together)
 */
public record ConnectorSnapshot(int id, int bodyA, int bodyB, double anchorAx, double anchorAy, double anchorBx,
        double anchorBy, double naturalLength, double length, double tension) {

    public Vec2 anchorA() {
        return new Vec2(anchorAx, anchorAy);
    }

    public Vec2 anchorB() {
        return new Vec2(anchorBx, anchorBy);
    }

    /** length / natural length: 1 at rest, below 1 compressed, above 1 stretched; +∞ for natural length 0 and length > 0. */
    public double stretch() {
        return naturalLength > 0.0 ? length / naturalLength : (length > 0.0 ? Double.POSITIVE_INFINITY : 1.0);
    }
}
