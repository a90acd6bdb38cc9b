package spacetow.level;

import crappy.math.Vec2;

/**
 * An elastic connector between two named bodies of a scene, anchored at local points of each.
 *
 * @param naturalLength rest length, or NaN for implicit: the anchors' distance when it is created
 * @param collide       whether the two connected bodies may still collide with each other
 */
public record ConnectorDef(String bodyA, Vec2 anchorA, String bodyB, Vec2 anchorB, double naturalLength,
        double stiffness, double damping, TruncationDef truncation, boolean collide) {
}
