package crappy.dynamics;

/**
 * Everything needed to create a joint, validated on construction. Each kind is a record:
 * {@link RevoluteJointDef}, {@link DistanceJointDef}, {@link WeldJointDef}. Anchors given in world
 * coordinates are fixed to each body as they are when the joint is created.
 */
public sealed interface JointDef permits RevoluteJointDef, DistanceJointDef, WeldJointDef {
    Body bodyA();

    Body bodyB();

    /** Whether the two bodies may still collide with each other (usually not: they overlap at the joint). */
    boolean collide();

    /** The checks every kind shares: two different bodies, not both unable to move. */
    static void checkBodies(Body a, Body b) {
        Checks.notNull("joint bodyA", a);
        Checks.notNull("joint bodyB", b);
        if (a == b) {
            throw new IllegalArgumentException("a joint needs two different bodies but both were " + a);
        }
        if (a.type() != BodyType.DYNAMIC && b.type() != BodyType.DYNAMIC) {
            throw new IllegalArgumentException("a joint needs a dynamic body but " + a + " and " + b
                    + " are both static or kinematic");
        }
    }
}
