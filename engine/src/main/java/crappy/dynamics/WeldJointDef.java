package crappy.dynamics;

import crappy.math.Vec2;

/**
 * Glues two bodies at a world point: that point stays together and so does their relative angle,
 * so they move as one rigid body.
 *
 * @param anchor the weld point, in world coordinates at creation
 */
public record WeldJointDef(Body bodyA, Body bodyB, Vec2 anchor, boolean collide) implements JointDef {
    public WeldJointDef {
        JointDef.checkBodies(bodyA, bodyB);
        Checks.finite("weld joint anchor", anchor);
    }
}
