package crappy.dynamics;

import crappy.math.Vec2;

/**
 * A rod between a point of each body: their distance stays {@code length}, rigidly, or as a damped
 * spring of the given frequency (the soft constraint of docs/joints.md).
 *
 * @param anchorA the point on bodyA, in its local coordinates (relative to its origin)
 * @param anchorB the point on bodyB, in its local coordinates
 * @param length the distance kept, >= 0, or NaN for the anchors' distance at creation
 * @param frequency 0 for a rigid rod; otherwise the spring's natural frequency in Hz (> 0)
 * @param dampingRatio the spring's damping ratio (>= 0; 1 is critical), unused when rigid
 */
public record DistanceJointDef(Body bodyA, Body bodyB, Vec2 anchorA, Vec2 anchorB, double length, double frequency,
        double dampingRatio, boolean collide) implements JointDef {

    public DistanceJointDef {
        JointDef.checkBodies(bodyA, bodyB);
        Checks.finite("distance joint anchorA", anchorA);
        Checks.finite("distance joint anchorB", anchorB);
        if (!Double.isNaN(length)) {
            Checks.nonNegative("distance joint length", length);
        }
        Checks.nonNegative("distance joint frequency", frequency);
        Checks.nonNegative("distance joint dampingRatio", dampingRatio);
    }

    /** A rigid rod between the two anchors, as long as they are apart at creation. */
    public static DistanceJointDef rod(Body a, Vec2 anchorA, Body b, Vec2 anchorB) {
        return new DistanceJointDef(a, b, anchorA, anchorB, Double.NaN, 0.0, 0.0, false);
    }

    /** True for a rigid rod. */
    public boolean rigid() {
        return frequency == 0.0;
    }
}
