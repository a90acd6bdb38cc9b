package crappy.world;

import crappy.dynamics.JointKind;

/**
 * One joint as it was at the end of an update: an immutable copy. The anchors coincide for a
 * satisfied hinge or weld; a distance joint's are its rod's ends.
 */
public record JointSnapshot(int id, JointKind kind, int bodyA, int bodyB, double anchorAx, double anchorAy,
        double anchorBx, double anchorBy) {
}
