package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyCallbacks;
import crappy.dynamics.BodyDef;
import crappy.dynamics.BodyType;
import crappy.dynamics.BodyView;
import crappy.dynamics.ConnectorDef;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** Collision layers, intangible bodies, connector-disabled pairs, frozen and kinematic bodies, callbacks. */
class CollisionFilterTest {
    private static final int SHIP = 1;
    private static final int WALL = 2;
    private static final int PAYLOAD = 4;
    private static final int DEBRIS = 8;
    private static final int FINISH = 16;

    /** Records every callback as text, in the order it arrives. */
    static final class Recorder implements BodyCallbacks {
        final String name;
        final List<String> log;

        Recorder(String name, List<String> log) {
            this.name = name;
            this.log = log;
        }

        @Override
        public void collidedWith(BodyView other) {
            log.add(name + " hit " + other.id());
        }

        @Override
        public void collidedWithTags(int tagBitsOr) {
            log.add(name + " tags " + tagBitsOr);
        }
    }

    private static void run(World w, int updates) {
        for (int i = 0; i < updates; i++) {
            w.update();
        }
    }

    private static World zeroGravity() {
        WorldConfig d = WorldConfig.DEFAULT;
        return new World(new WorldConfig(Vec2.ZERO, d.deltaT(), d.iterations(), d.substeps(), d.integrator()));
    }

    /** SpaceTow's layers: debris passes through the ship but lands on the walls. */
    @Test
    void layersFollowTheSeedsMaskSemantics() {
        World w = new World();
        w.addBody(BodyDef.staticBody(PolygonShape.box(10, 0.5)).withPosition(0, -0.5)
                .withTags(WALL, SHIP | PAYLOAD | DEBRIS).withMaterial(0, 0.5));
        Body ship = w.addBody(BodyDef.dynamic(PolygonShape.box(1, 0.25)).withPosition(0, 0.25)
                .withTags(SHIP, WALL | PAYLOAD).withMaterial(0, 0.5));
        Body debris = w.addBody(BodyDef.dynamic(CircleShape.of(0.1)).withPosition(0, 2)
                .withTags(DEBRIS, DEBRIS | WALL).withMaterial(0, 0.5));
        Body payload = w.addBody(BodyDef.dynamic(CircleShape.of(0.2)).withPosition(0.5, 2)
                .withTags(PAYLOAD, SHIP | WALL | FINISH).withMaterial(0, 0.5));
        run(w, 100);
        assertEquals(0.25, ship.position().y(), 0.01, "the ship rests on the wall");
        assertEquals(0.1, debris.position().y(), 0.01, "debris falls through the ship onto the wall");
        assertEquals(0.5 + 0.2, payload.position().y(), 0.01, "the payload lands on the ship");
    }

    /** A pair collides only when each body's mask accepts the other's tags. */
    @Test
    void oneSidedAcceptanceIsNotEnough() {
        World w = new World();
        w.addBody(BodyDef.staticBody(PolygonShape.box(10, 0.5)).withPosition(0, -0.5).withTags(WALL, -1));
        Body lower = w.addBody(BodyDef.dynamic(PolygonShape.box(1, 0.25)).withPosition(0, 0.25)
                .withTags(SHIP, WALL | PAYLOAD));
        Body upper = w.addBody(BodyDef.dynamic(CircleShape.of(0.1)).withPosition(0, 2).withTags(DEBRIS, -1));
        run(w, 100);
        assertEquals(0.25, lower.position().y(), 0.01);
        assertEquals(0.1, upper.position().y(), 0.01, "upper accepts anything, but lower does not accept debris");
    }

    /** Intangible bodies report contacts but apply no force: the ball falls exactly as in free fall. */
    @Test
    void intangibleBodyCallsBackButDoesNotPush() {
        List<String> log = new ArrayList<>();
        World w = new World();
        Body line = w.addBody(BodyDef.staticBody(PolygonShape.box(5, 0.05)).withTags(FINISH, PAYLOAD)
                .withIntangible(true).withCallbacks(new Recorder("finish", log)));
        Body ball = w.addBody(BodyDef.dynamic(CircleShape.of(0.2)).withPosition(0, 1).withTags(PAYLOAD, -1)
                .withCallbacks(new Recorder("ball", log)));
        World free = new World();
        Body freeBall = free.addBody(BodyDef.dynamic(CircleShape.of(0.2)).withPosition(0, 1));
        for (int i = 0; i < 50; i++) {
            w.update();
            free.update();
            assertEquals(Double.doubleToRawLongBits(freeBall.position().y()), Double.doubleToRawLongBits(ball.position().y()));
            assertEquals(Double.doubleToRawLongBits(freeBall.velocity().y()), Double.doubleToRawLongBits(ball.velocity().y()));
        }
        assertTrue(log.contains("finish hit " + ball.id()), "the finish line learns the ball crossed it");
        assertTrue(log.contains("ball hit " + line.id()));
        assertTrue(log.contains("finish tags " + PAYLOAD));
        assertTrue(log.contains("ball tags " + FINISH));
    }

    /** Bodies joined by a connector with collisions disabled pass through each other; enabled, they collide. */
    @Test
    void connectorWithCollisionsDisabledLetsItsBodiesOverlap() {
        for (boolean enabled : new boolean[] {false, true}) {
            World w = zeroGravity();
            Body a = w.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(0, 0).withMaterial(0, 0));
            Body b = w.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(-3, 0).withVelocity(3, 0)
                    .withMaterial(0, 0));
            // a spring so weak (k = 1e-9) that it moves nothing measurably: only the collision flag matters
            w.addConnector(ConnectorDef.between(a, b, 1e-9).withCollisionsEnabled(enabled));
            run(w, 100);
            if (enabled) {
                assertTrue(b.position().x() < a.position().x() - 0.99, "with collisions b stays left of a");
            } else {
                assertTrue(b.position().x() > 2.5, "without collisions b passes through a, at " + b.position());
                assertEquals(0.0, a.velocity().x(), 1e-6);
            }
        }
    }

    /** A frozen body is immovable (its position keeps its bits), learns it was hit, and falls once unfrozen. */
    @Test
    void frozenBodyIsImmovableAndLearnsItWasHit() {
        List<String> log = new ArrayList<>();
        World w = new World();
        Body payload = w.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(0, 2)
                .withFrozen(true, true).withCallbacks(new Recorder("payload", log)));
        Body ship = w.addBody(BodyDef.dynamic(CircleShape.of(0.2)).withPosition(0.2, 4));
        w.update();
        Vec2 start = payload.position();
        run(w, 100);
        assertEquals(Double.doubleToRawLongBits(start.x()), Double.doubleToRawLongBits(payload.position().x()));
        assertEquals(Double.doubleToRawLongBits(start.y()), Double.doubleToRawLongBits(payload.position().y()));
        assertTrue(log.contains("payload hit " + ship.id()), "the frozen payload learns the ship hit it");
        assertTrue(ship.position().y() > 2.5 - 0.01, "the ship rests on the frozen payload, at " + ship.position());
        payload.setPositionFrozen(false);
        payload.setRotationFrozen(false);
        run(w, 25);
        assertTrue(payload.position().y() < 1.0, "unfrozen, the payload falls");
    }

    /** A kinematic platform lifts a box; contacts never change the platform's velocity. */
    @Test
    void kinematicPlatformPushesAndKeepsItsVelocity() {
        World w = new World();
        Body platform = w.addBody(BodyDef.of(BodyType.KINEMATIC, PolygonShape.box(2, 0.25)).withVelocity(0, 1));
        Body box = w.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(0, 0.75));
        run(w, 50);
        assertEquals(Double.doubleToRawLongBits(1.0), Double.doubleToRawLongBits(platform.velocity().y()));
        assertEquals(1.0, box.velocity().y(), 1e-3);
        assertEquals(platform.position().y() + 0.75, box.position().y(), 2e-3);
    }

    /** Within an iteration: every touching pair's collidedWith in id order, then each body's tags in id order. */
    @Test
    void callbacksComePairByPairThenTagsByBody() {
        List<String> log = new ArrayList<>();
        World w = zeroGravity();
        Body a = w.addBody(BodyDef.dynamic(CircleShape.of(0.5)).withPosition(0, 0).withTags(1, -1)
                .withCallbacks(new Recorder("a", log)));
        Body b = w.addBody(BodyDef.dynamic(CircleShape.of(0.5)).withPosition(0.99, 0).withTags(2, -1)
                .withCallbacks(new Recorder("b", log)));
        Body c = w.addBody(BodyDef.dynamic(CircleShape.of(0.5)).withPosition(-0.99, 0).withTags(4, -1)
                .withCallbacks(new Recorder("c", log)));
        w.update(new WorldConfig(Vec2.ZERO, 0.0002, 1, 1, WorldConfig.DEFAULT_INTEGRATOR));
        assertEquals(List.of("a hit " + b.id(), "b hit " + a.id(), "a hit " + c.id(), "c hit " + a.id(),
                "a tags 6", "b tags 1", "c tags 1"), log);
    }
}
