package crappy.dynamics;

import crappy.math.Vec2;

/**
 * A hinge at a world point: both bodies keep that point together and turn freely about it.
 *
 * @param anchor the hinge, in world coordinates at creation
 * @param limited whether the relative angle (bodyB's angle − bodyA's, from its value at creation)
 *     is kept within [lowerAngle, upperAngle]
 * @param motor whether a motor drives the relative angular velocity towards {@code motorSpeed}
 * @param maxMotorTorque the most torque (N·m) the motor may exert
 */
public record RevoluteJointDef(Body bodyA, Body bodyB, Vec2 anchor, boolean limited, double lowerAngle,
        double upperAngle, boolean motor, double motorSpeed, double maxMotorTorque, boolean collide)
        implements JointDef {

    public RevoluteJointDef {
        JointDef.checkBodies(bodyA, bodyB);
        Checks.finite("revolute joint anchor", anchor);
        if (limited) {
            Checks.finite("revolute joint lowerAngle", lowerAngle);
            Checks.finite("revolute joint upperAngle", upperAngle);
            if (!(lowerAngle <= upperAngle)) {
                throw new IllegalArgumentException("revolute joint lowerAngle must be <= upperAngle but was "
                        + lowerAngle + " > " + upperAngle);
            }
        }
        if (motor) {
            Checks.finite("revolute joint motorSpeed", motorSpeed);
            Checks.nonNegative("revolute joint maxMotorTorque", maxMotorTorque);
        }
    }

    /** A free hinge at {@code anchor}, the bodies not colliding with each other. */
    public static RevoluteJointDef hinge(Body a, Body b, Vec2 anchor) {
        return new RevoluteJointDef(a, b, anchor, false, 0.0, 0.0, false, 0.0, 0.0, false);
    }

    public RevoluteJointDef withLimits(double lower, double upper) {
        return new RevoluteJointDef(bodyA, bodyB, anchor, true, lower, upper, motor, motorSpeed, maxMotorTorque,
                collide);
    }

    public RevoluteJointDef withMotor(double speed, double maxTorque) {
        return new RevoluteJointDef(bodyA, bodyB, anchor, limited, lowerAngle, upperAngle, true, speed, maxTorque,
                collide);
    }
}
