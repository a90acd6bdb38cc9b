package spacetow.game;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyCallbacks;
import crappy.dynamics.BodyDef;
import crappy.dynamics.BodyView;
import crappy.geometry.CircleShape;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import spacetow.input.Control;
import spacetow.input.InputFrame;
import spacetow.level.LevelDef;

/**
 * The collision layers of docs/game-rules.md, rule by rule: first every pair of layers in the real engine (two
 * overlapping discs carrying the layers' tags and masks: do they touch?), then the rules as the
 * game plays them.
 */
class CollisionLayerTest {
    private static final InputFrame UP = InputFrame.NONE.with(Control.THRUST);
    private static final InputFrame TOW = InputFrame.NONE.with(Control.TOW);

    static Stream<Arguments> pairs() {
        List<Arguments> pairs = new ArrayList<>();
        Layer[] layers = Layer.values();
        for (int i = 0; i < layers.length; i++) {
            for (int j = i; j < layers.length; j++) {
                String verdict = layers[i].touches(layers[j]) ? "touch" : "never touch";
                pairs.add(Arguments.of(layers[i].name().toLowerCase() + " and " + layers[j].name().toLowerCase()
                        + " " + verdict, layers[i], layers[j]));
            }
        }
        return pairs.stream();
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("pairs")
    void engineHonoursTheLayerTable(String rule, Layer a, Layer b) {
        World world = new World(WorldConfig.DEFAULT.withGravity(0.0, 0.0));
        List<BodyView> touchedByA = new ArrayList<>();
        // A moves towards B at 1 unit/s; in zero gravity only a contact can change that.
        Body bodyA = world.addBody(disc(a, Vec2.ZERO).withVelocity(1.0, 0.0).withCallbacks(new BodyCallbacks() {
            @Override
            public void collidedWith(BodyView other) {
                touchedByA.add(other);
            }
        }));
        Body bodyB = world.addBody(disc(b, new Vec2(0.3, 0.0)));
        world.update();
        assertEquals(a.touches(b), !touchedByA.isEmpty(), rule);
        boolean pushed = bodyA.velocity().x() != 1.0;
        // Only tangible pairs push each other apart; the finish line is intangible.
        boolean tangible = a != Layer.FINISH_LINE && b != Layer.FINISH_LINE;
        assertEquals(a.touches(b) && tangible, pushed, rule + ": pushed apart");
        assertTrue(bodyB.isInWorld());
    }

    /** A disc of radius 0.2 on {@code layer}, as the game configures that layer's bodies. */
    private static BodyDef disc(Layer layer, Vec2 at) {
        return BodyDef.dynamic(new CircleShape(Vec2.ZERO, 0.2))
                .withPosition(at.x(), at.y())
                .withTags(layer.tag(), layer.canCollideWith())
                .withIntangible(layer == Layer.FINISH_LINE);
    }

    @Test
    void shipCrashesIntoTheFrozenPayloadBeforeTowingAndUnfreezesIt() {
        // Payload just below the ship, overlapping its rear edge: they touch in the first update.
        GameSession session = TestLevels.session(TestLevels.weightless("[0, -0.3]"));
        List<GameEvent> events = session.step(InputFrame.NONE);
        assertEquals(new GameEvent.Unfrozen(0, Role.PAYLOAD), events.get(0));
        GameEvent.Crash crash = (GameEvent.Crash) events.get(1);
        assertEquals(Role.SHIP, crash.what());
        assertEquals(Layer.PAYLOAD, crash.hit());
        assertEquals(Phase.CRASHED, session.phase());
        assertNull(session.ship());
        assertFalse(session.isPayloadFrozen());
    }

    @Test
    void towedPayloadCannotCollideWithTheShip() {
        // Same overlap, but the rope is attached in the same update: collisions are disabled first.
        GameSession session = TestLevels.session(TestLevels.weightless("[0, -0.3]"));
        session.step(TOW);
        for (int i = 0; i < 50; i++) {
            session.step(UP);
        }
        assertTrue(session.isTowing());
        assertEquals(Phase.PLAYING, session.phase());
        assertTrue(session.events().stream().noneMatch(e -> e instanceof GameEvent.Crash));
    }

    @Test
    void shipCrashesIntoAWall() {
        // A floor 1 unit below the ship: released, it falls onto it.
        LevelDef level = TestLevels.open("[0, -0.95]", "[0, 0]", "[10, 10]", "{ \"start\": [90, -90], \"end\": [90, 90] }",
                "{ \"kind\": \"edge\", \"start\": [-5, -1], \"end\": [5, -1], \"depth\": 0.5 }", "");
        GameSession session = TestLevels.session(level);
        session.step(UP);
        GameEvent.Crash crash = runUntil(session, GameEvent.Crash.class, 200);
        assertEquals(Role.SHIP, crash.what());
        assertEquals(Layer.WALLS, crash.hit());
        // It fell from rest to the floor: the crash site is just above it, under the start.
        assertEquals(0.0, crash.where().x(), 1e-9);
        assertTrue(crash.where().y() < -0.5 && crash.where().y() > -1.0, crash.where().toString());
        GameEvent.DebrisSpawned debris = (GameEvent.DebrisSpawned) session.events().get(session.events().size() - 1);
        assertEquals(Rules.DEBRIS_PIECES, debris.count());
    }

    @Test
    void payloadCrashesIntoAWallAndTheRopeGoesWithIt() {
        // Rope attached, then ship and payload fall together onto a floor; the payload, hanging lower, hits first.
        LevelDef level = TestLevels.open("[0, -0.95]", "[0, 0]", "[0, -1]", "{ \"start\": [90, -90], \"end\": [90, 90] }",
                "{ \"kind\": \"edge\", \"start\": [-5, -3], \"end\": [5, -3], \"depth\": 0.5 }", "");
        GameSession session = TestLevels.session(level);
        session.step(TOW);
        session.step(UP);
        GameEvent.TowBroken broken = runUntil(session, GameEvent.TowBroken.class, 300);
        assertEquals(TowBreak.PAYLOAD_CRASHED, broken.reason());
        GameEvent.Crash crash = (GameEvent.Crash) session.events().get(session.events().indexOf(broken) + 1);
        assertEquals(Role.PAYLOAD, crash.what());
        assertEquals(Layer.WALLS, crash.hit());
        assertNull(session.payload());
        assertNotNull(session.ship(), "the ship is still falling");
    }

    @Test
    void payloadCrossingTheFinishLineWinsButTheShipPassesThroughIt() {
        // Finish line 1 unit above the ship; the ship tows the payload up through it.
        LevelDef level = TestLevels.open("[0, 0]", "[0, 0]", "[0, -1]", "{ \"start\": [-5, 1], \"end\": [5, 1] }", "", "");
        GameSession session = TestLevels.session(level);
        session.step(TOW);
        int shipCrossed = -1;
        GameEvent.Win win = null;
        for (int i = 0; i < 400 && win == null; i++) {
            for (GameEvent e : session.step(UP)) {
                win = e instanceof GameEvent.Win w ? w : win;
            }
            if (shipCrossed < 0 && session.ship().centerOfMass().y() > 1.3) {
                shipCrossed = session.updates();
                assertEquals(Phase.PLAYING, session.phase(), "the ship crossing is no win");
            }
        }
        assertNotNull(win);
        assertTrue(shipCrossed > 0 && shipCrossed < win.update(), "the ship went through first, unhindered");
        assertEquals(0.0, session.ship().velocity().x(), 0.0, "nothing pushed the ship sideways");
        assertTrue(session.events().stream().noneMatch(e -> e instanceof GameEvent.Crash));
        assertEquals(Phase.WON, session.phase());
        assertFalse(session.isTowing(), "the rope breaks at the win");
    }

    @Test
    void debrisFallsThroughTheFrozenPayloadWithoutTouchingIt() {
        // The ship crashes onto a ledge just above the payload's level; its debris rains down past
        // the payload (layers: debris never touches the payload), which stays frozen and whole.
        LevelDef level = TestLevels.open("[0, -0.95]", "[0, 0]", "[0, -1.6]", "{ \"start\": [90, -90], \"end\": [90, 90] }",
                "{ \"kind\": \"edge\", \"start\": [-0.2, -1], \"end\": [0.2, -1], \"depth\": 0.1 },"
                        + " { \"kind\": \"edge\", \"start\": [-5, -4], \"end\": [5, -4], \"depth\": 0.5 }", "");
        GameSession session = TestLevels.session(level);
        session.step(UP);
        runUntil(session, GameEvent.DebrisSpawned.class, 200);
        for (int i = 0; i < 300; i++) {
            session.step(InputFrame.NONE);
        }
        assertTrue(session.isPayloadFrozen());
        assertNotNull(session.payload());
        long debrisBelowPayload = session.snapshot().bodies().stream()
                .filter(b -> b.tags() == Layer.DEBRIS.tag() && b.y() < -2.0).count();
        assertTrue(debrisBelowPayload > 0, "some debris fell past the payload to the floor");
        assertEquals(1, session.events().stream().filter(e -> e instanceof GameEvent.Crash).count());
    }

    private static <T extends GameEvent> T runUntil(GameSession session, Class<T> kind, int limit) {
        for (int i = 0; i < limit; i++) {
            for (GameEvent e : session.step(InputFrame.NONE)) {
                if (kind.isInstance(e)) {
                    return kind.cast(e);
                }
            }
        }
        throw new AssertionError("no " + kind.getSimpleName() + " within " + limit + " updates");
    }
}
