package crappy.dynamics;

/**
 * One contact point of the last iteration of an update, as the narrow phase found it and the
 * solver left its impulses: a read-only copy, so nothing a reader does can reach the solver.
 *
 * @param bodyA id of the lower-id body of the pair
 * @param bodyB id of the other body
 * @param x world position of the point (midway between the two surfaces), m
 * @param y see {@code x}
 * @param normalX unit normal pointing from A to B
 * @param normalY see {@code normalX}
 * @param separation distance along the normal: negative when overlapping, positive for a
 *     speculative point not yet touching, m
 * @param normalImpulse the accumulated normal impulse of the iteration, N·s (0 for a sensor pair)
 * @param tangentImpulse the accumulated friction impulse along the tangent (the normal turned a
 *     quarter clockwise), N·s
 */
public record ContactPoint(int bodyA, int bodyB, double x, double y, double normalX, double normalY,
        double separation, double normalImpulse, double tangentImpulse) {
}
