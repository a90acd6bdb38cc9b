package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.Connector;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.Integrator;
import crappy.dynamics.Truncation;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import org.junit.jupiter.api.Test;

/**
 * Off-centre anchors: the connector's force F acts at the anchor, so the body gets F/m linearly and
 * the torque r × F about its centre of mass. One semi-implicit Euler sub-step of h from rest gives
 * exactly v = F·h/m and ω = τ·h/I with the force of the initial state, so the comparison is to
 * rounding (1e-12 relative).
 */
class ConnectorAnchorTest {
    private static final double H = 1e-3;
    private static final double K = 10.0;

    private static World oneStepWorld() {
        return new World(Scenes.coarse(Integrator.SEMI_IMPLICIT_EULER, H, 0.0, 0.0));
    }

    @Test
    void offCentreAnchorGivesTheLeverArmTorque() {
        World world = oneStepWorld();
        Body box = world.addBody(BodyDef.dynamic(PolygonShape.box(1.0, 0.25)));
        Body post = world.addBody(BodyDef.staticBody(CircleShape.of(0.1)).withPosition(0.5, 2.0));
        // Anchor 0.5 right of the centre; the post 2 above it; natural length 1 => tension k·1 = 10, straight up.
        Connector c = world.addConnector(new ConnectorDef(box, new Vec2(0.5, 0.0), post, Vec2.ZERO, 1.0, K, 0.0,
                Truncation.none(), true));
        world.update();
        double tension = K * (2.0 - 1.0);
        assertEquals(tension, c.tension(), 1e-12);
        double torque = 0.5 * tension; // r × F = (0.5, 0) × (0, 10)
        assertEquals(0.0, box.velocityX(), 1e-15);
        assertEquals(tension / box.mass() * H, box.velocityY(), 1e-12 * tension / box.mass() * H);
        assertEquals(torque / box.inertia() * H, box.angularVelocity(), 1e-12 * torque / box.inertia() * H);
    }

    @Test
    void anchorOnTheLineOfForceThroughTheCentreGivesNoTorque() {
        World world = oneStepWorld();
        // Turned a quarter turn: local (0.5, 0) is world (0, 0.5), in line with the vertical pull.
        Body box = world.addBody(BodyDef.dynamic(PolygonShape.box(1.0, 0.25)).withAngle(DMath.PI / 2));
        Body post = world.addBody(BodyDef.staticBody(CircleShape.of(0.1)).withPosition(0.0, 3.0));
        world.addConnector(ConnectorDef.between(box, post, K).withAnchors(new Vec2(0.5, 0.0), Vec2.ZERO)
                .withNaturalLength(1.0));
        world.update();
        assertEquals(0.0, box.angularVelocity(), 1e-12);
        assertEquals(K * 1.5 / box.mass() * H, box.velocityY(), 1e-12);
    }

    @Test
    void leverArmIsMeasuredFromTheCentreOfMassNotTheOrigin() {
        World world = oneStepWorld();
        // A disc centred 1 right of its body origin: anchoring at the origin is 1 left of the centre of mass.
        Body disc = world.addBody(BodyDef.dynamic(new CircleShape(new Vec2(1.0, 0.0), 0.5)));
        Body post = world.addBody(BodyDef.staticBody(CircleShape.of(0.1)).withPosition(0.0, 2.0));
        world.addConnector(ConnectorDef.between(disc, post, K).withNaturalLength(1.0));
        world.update();
        double torque = -1.0 * K; // (-1, 0) × (0, 10)
        assertEquals(torque / disc.inertia() * H, disc.angularVelocity(), 1e-12 * Math.abs(torque / disc.inertia() * H));
    }

    @Test
    void equalAndOppositeForcesBetweenTwoDynamicBodies() {
        World world = oneStepWorld();
        Body a = world.addBody(BodyDef.dynamic(Scenes.discOfMass(1.0)));
        Body b = world.addBody(BodyDef.dynamic(Scenes.discOfMass(3.0)).withPosition(3.0, 4.0));
        world.addConnector(ConnectorDef.between(a, b, K).withNaturalLength(4.0));
        world.update();
        // Momentum is conserved: m_a·v_a + m_b·v_b = 0 (to rounding).
        assertEquals(0.0, a.mass() * a.velocityX() + b.mass() * b.velocityX(), 1e-15);
        assertEquals(0.0, a.mass() * a.velocityY() + b.mass() * b.velocityY(), 1e-15);
        // Stretched by 1 along (0.6, 0.8): A is pulled towards B.
        assertEquals(K * 0.6 / a.mass() * H, a.velocityX(), 1e-15);
        assertEquals(K * 0.8 / a.mass() * H, a.velocityY(), 1e-15);
    }
}
