package crappy.dynamics;

import static crappy.dynamics.BodyForceSemanticsTest.assertMessage;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** Every definition rejects NaN, infinities and impossible values, naming the field and the value. */
class BadInputTest {
    private static final CircleShape DISC = CircleShape.of(0.5);

    @Test
    void bodyDefinitions() {
        BodyDef ok = BodyDef.dynamic(DISC);
        assertMessage(() -> ok.withPosition(Double.NaN, 0), "body position must be finite but was Vec2[x=NaN");
        assertMessage(() -> ok.withAngle(Double.POSITIVE_INFINITY), "body angle must be finite but was Infinity");
        assertMessage(() -> ok.withVelocity(0, Double.NEGATIVE_INFINITY), "body velocity must be finite");
        assertMessage(() -> ok.withAngularVelocity(Double.NaN), "body angularVelocity must be finite but was NaN");
        assertMessage(() -> ok.withDensity(-1.0), "body density must be >= 0 and finite but was -1.0");
        assertMessage(() -> ok.withDensity(Double.NaN), "body density must be >= 0 and finite but was NaN");
        assertMessage(() -> ok.withDensity(0.0), "a dynamic body needs mass > 0 but its circle shape at density 0.0"
                + " has mass 0.0");
        assertMessage(() -> BodyDef.kinematic(new EdgeShape(Vec2.ZERO, Vec2.UNIT_X, 0.1)),
                "a kinematic body needs mass > 0 but its edge shape");
        assertMessage(() -> BodyDef.staticBody(DISC).withVelocity(1, 0), "a static body cannot move");
        assertMessage(() -> ok.withMaterial(1.5, 0.1), "body restitution must be in [0, 1] but was 1.5");
        assertMessage(() -> ok.withMaterial(0.5, -0.1), "body friction must be >= 0 and finite but was -0.1");
        assertMessage(() -> BodyDef.dynamic(null), "body shape must not be null");
        assertMessage(() -> ok.withCallbacks(null), "body callbacks must not be null");
    }

    @Test
    void connectorDefinitions() {
        World world = new World();
        Body a = world.addBody(BodyDef.dynamic(DISC));
        Body b = world.addBody(BodyDef.dynamic(DISC).withPosition(2, 0));
        ConnectorDef ok = ConnectorDef.between(a, b, 10);
        assertMessage(() -> ConnectorDef.between(a, a, 10), "a connector needs two different bodies but both were body 0");
        assertMessage(() -> ok.withNaturalLength(-1.0), "connector naturalLength must be >= 0 (or non-finite for the"
                + " current distance) but was -1.0");
        assertMessage(() -> ConnectorDef.between(a, b, Double.NaN), "connector springConstant must be >= 0 and finite"
                + " but was NaN");
        assertMessage(() -> ConnectorDef.between(a, b, -5), "connector springConstant must be >= 0 and finite but was -5.0");
        assertMessage(() -> ok.withDamping(Double.POSITIVE_INFINITY), "connector damping must be >= 0 and finite but"
                + " was Infinity");
        assertMessage(() -> ok.withTruncation(null), "connector truncation must not be null");
        assertMessage(() -> ok.withAnchors(new Vec2(Double.NaN, 0), Vec2.ZERO), "connector localAnchorA must be finite");
        assertMessage(() -> ConnectorDef.between(null, b, 1), "connector bodyA must not be null");
    }

    @Test
    void nonFiniteNaturalLengthFallsBackToTheCurrentDistance() {
        World world = new World();
        Body a = world.addBody(BodyDef.dynamic(DISC));
        Body b = world.addBody(BodyDef.dynamic(DISC).withPosition(3, 4));
        List<Connector> implicit = new ArrayList<>();
        for (double length : new double[] {Double.NaN, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY}) {
            implicit.add(world.addConnector(ConnectorDef.between(a, b, 10).withNaturalLength(length)));
        }
        Connector offset = world.addConnector(ConnectorDef.between(a, b, 10).withAnchors(new Vec2(0, 1), Vec2.ZERO));
        Connector explicit = world.addConnector(ConnectorDef.between(a, b, 10).withNaturalLength(2.0));
        assertTrue(Double.isNaN(offset.naturalLength()), "measured when it joins the world, not before");
        assertEquals(2.0, explicit.naturalLength());
        world.update();
        for (Connector c : implicit) {
            assertEquals(5.0, c.naturalLength());
        }
        assertEquals(Math.sqrt(9 + 9), offset.naturalLength(), 1e-15);
    }

    @Test
    void worldConfigurations() {
        WorldConfig ok = WorldConfig.DEFAULT;
        assertMessage(() -> ok.withDeltaT(0.0), "world deltaT must be > 0 and finite but was 0.0");
        assertMessage(() -> ok.withDeltaT(-0.02), "world deltaT must be > 0 and finite but was -0.02");
        assertMessage(() -> ok.withDeltaT(Double.NaN), "world deltaT must be > 0 and finite but was NaN");
        assertMessage(() -> ok.withDeltaT(Double.POSITIVE_INFINITY), "world deltaT must be > 0 and finite but was Infinity");
        assertMessage(() -> ok.withIterations(0), "world iterations must be >= 1 but was 0");
        assertMessage(() -> ok.withSubsteps(-3), "world substeps must be >= 1 but was -3");
        assertMessage(() -> ok.withGravity(Double.NaN, 0), "world gravity must be finite but was Vec2[x=NaN");
        assertMessage(() -> ok.withIntegrator(null), "world integrator must not be null");
        assertMessage(() -> new World(null), "world config must not be null");
    }
}
