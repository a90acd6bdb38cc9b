package crappy.dynamics;

import crappy.math.Vec2;
import java.util.function.DoubleUnaryOperator;

/**
 * An elastic connector between two bodies ({@link Connector}), validated on construction.
 *
 * @param localAnchorA where it attaches to A, in A's local coordinates (relative to A's origin)
 * @param localAnchorB where it attaches to B, in B's local coordinates
 * @param naturalLength rest length, >= 0; a non-finite value (use {@link #IMPLICIT_LENGTH}) means
 *     the distance between the anchors when the connector joins the world
 * @param springConstant Hooke's k, >= 0 (N/m)
 * @param damping c, >= 0 (N·s/m): tension gains c times the rate the length grows
 * @param truncation applied to the raw tension k·(d - L) + c·ḋ; see {@link Truncation}
 * @param collisionsEnabled false keeps A and B from colliding with each other while connected
 */
public record ConnectorDef(Body bodyA, Vec2 localAnchorA, Body bodyB, Vec2 localAnchorB, double naturalLength,
        double springConstant, double damping, DoubleUnaryOperator truncation, boolean collisionsEnabled) {

    /** Natural length that means "the current distance between the anchors". */
    public static final double IMPLICIT_LENGTH = Double.NaN;

    public ConnectorDef {
        Checks.notNull("connector bodyA", bodyA);
        Checks.notNull("connector bodyB", bodyB);
        if (bodyA == bodyB) {
            throw new IllegalArgumentException("a connector needs two different bodies but both were " + bodyA);
        }
        Checks.finite("connector localAnchorA", localAnchorA);
        Checks.finite("connector localAnchorB", localAnchorB);
        if (Double.isFinite(naturalLength) && naturalLength < 0.0) {
            throw new IllegalArgumentException("connector naturalLength must be >= 0 (or non-finite for the current"
                    + " distance) but was " + naturalLength);
        }
        Checks.nonNegative("connector springConstant", springConstant);
        Checks.nonNegative("connector damping", damping);
        Checks.notNull("connector truncation", truncation);
    }

    /**
     * A connector between the two origins with the current distance as natural length, no damping,
     * no truncation and collisions enabled.
     */
    public static ConnectorDef between(Body a, Body b, double springConstant) {
        return new ConnectorDef(a, Vec2.ZERO, b, Vec2.ZERO, IMPLICIT_LENGTH, springConstant, 0.0, Truncation.none(),
                true);
    }

    public ConnectorDef withAnchors(Vec2 anchorA, Vec2 anchorB) {
        return new ConnectorDef(bodyA, anchorA, bodyB, anchorB, naturalLength, springConstant, damping, truncation,
                collisionsEnabled);
    }

    public ConnectorDef withNaturalLength(double length) {
        return new ConnectorDef(bodyA, localAnchorA, bodyB, localAnchorB, length, springConstant, damping, truncation,
                collisionsEnabled);
    }

    public ConnectorDef withDamping(double c) {
        return new ConnectorDef(bodyA, localAnchorA, bodyB, localAnchorB, naturalLength, springConstant, c, truncation,
                collisionsEnabled);
    }

    public ConnectorDef withTruncation(DoubleUnaryOperator rule) {
        return new ConnectorDef(bodyA, localAnchorA, bodyB, localAnchorB, naturalLength, springConstant, damping, rule,
                collisionsEnabled);
    }

    public ConnectorDef withCollisionsEnabled(boolean enabled) {
        return new ConnectorDef(bodyA, localAnchorA, bodyB, localAnchorB, naturalLength, springConstant, damping,
                truncation, enabled);
    }
}
