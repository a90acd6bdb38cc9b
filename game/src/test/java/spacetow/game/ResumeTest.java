package spacetow.game;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyState;
import crappy.dynamics.Connector;
import crappy.dynamics.ConnectorState;
import crappy.dynamics.DynamicsState;
import crappy.dynamics.JointsState;
import crappy.dynamics.WarmStartState;
import crappy.world.WorldState;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;
import spacetow.level.LevelCatalog;
import spacetow.level.LevelDef;
import spacetow.level.SceneFiles;

/**
 * A session resumed from a stored state ({@link GameSession#resume}) on a fresh world, as another
 * process would, continues exactly as the uninterrupted session: the same state hash, game state
 * and events after every update to the end of the script. The engine state is handed over by body
 * and connector ids only, never by the original's objects, as a trace keyframe hands it over.
 */
class ResumeTest {
    private static final long SEED = 1L;
    private static final List<LevelDef> LEVELS = LevelCatalog.shipped().levels();

    static Stream<String> scripts() {
        List<String> names = new ArrayList<>();
        for (int level = 1; level <= 3; level++) {
            for (String kind : List.of("complete", "crash", "lose")) {
                names.add("level" + level + "-" + kind);
            }
        }
        return names.stream();
    }

    /** One stored resume point: the engine state and the game state after {@code update}. */
    private record Point(String why, int update, WorldState world, SessionState session) {
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("scripts")
    void aResumedSessionContinuesExactlyAsTheOriginal(String script) throws IOException {
        Path file = Path.of(System.getProperty("spacetow.repo.root", ".."), "fixtures", "inputs", script + ".txt");
        List<InputFrame> frames = InputScript.read(file).frames();
        int level = Integer.parseInt(script.substring(5, 6)) - 1;
        GameSession original = new GameSession(LEVELS, level, SEED);
        List<Long> hashes = new ArrayList<>();
        List<SessionState> states = new ArrayList<>();
        List<List<GameEvent>> events = new ArrayList<>();
        Map<String, Point> points = new LinkedHashMap<>();
        int since = 0;
        Phase lastPhase = original.phase();
        boolean lastTowing = false;
        int lastLevel = level;
        for (InputFrame frame : frames) {
            events.add(original.step(frame));
            hashes.add(original.stateHash());
            states.add(original.captureSession());
            boolean changed = original.phase() != lastPhase || original.isTowing() != lastTowing
                    || original.levelIndex() != lastLevel;
            since = changed ? 0 : since + 1;
            lastPhase = original.phase();
            lastTowing = original.isTowing();
            lastLevel = original.levelIndex();
            // A few updates into each situation, so that contacts and the rope are well under way.
            String why = original.updates() == 100 ? "early"
                    : since != 7 ? null
                    : original.levelIndex() != level ? "next level"
                    : original.isTowing() ? "towing"
                    : original.phase() == Phase.CRASHED ? "crashed, before the respawn"
                    : original.phase() == Phase.WON ? "won, before the next level" : null;
            if (why != null && !points.containsKey(why)) {
                points.put(why, new Point(why, original.updates(), original.captureWorld(), original.captureSession()));
            }
        }
        for (String expected : expectedPoints(script)) {
            assertNotNull(points.get(expected), script + " never reached: " + expected + "; reached " + points.keySet());
        }
        for (Point point : points.values()) {
            GameSession resumed = GameSession.resume(LEVELS, SEED, point.session(), byIds(point.world()));
            assertEquals(point.session(), resumed.captureSession(), point.why());
            for (int u = point.update() + 1; u <= frames.size(); u++) {
                String where = script + " resumed after update " + point.update() + " (" + point.why() + "), update " + u;
                List<GameEvent> stepEvents = resumed.step(frames.get(u - 1));
                assertEquals(hashes.get(u - 1), resumed.stateHash(), where);
                assertEquals(events.get(u - 1), stepEvents, where);
                assertEquals(states.get(u - 1), resumed.captureSession(), where);
            }
        }
    }

    private static List<String> expectedPoints(String script) {
        if (script.endsWith("complete")) {
            return script.startsWith("level3") ? List.of("early", "towing", "won, before the next level")
                    : List.of("early", "towing", "won, before the next level", "next level");
        }
        if (script.endsWith("crash")) {
            return List.of("early", "crashed, before the respawn");
        }
        return List.of("early", "towing", "crashed, before the respawn");
    }

    /** A level's own connector with an implicit length keeps the length it measured at the level's start. */
    @Test
    void aLevelConnectorWithAnImplicitLengthResumesExactly() {
        String text = "{ \"format\": \"spacetow-level\", \"version\": 1, \"name\": \"pendulum\","
                + " \"world\": { \"gravity\": [0, -1] },"
                + " \"bodies\": [ { \"name\": \"pivot\", \"type\": \"static\", \"position\": [50, 50],"
                + " \"shape\": { \"kind\": \"circle\", \"radius\": 0.05 }, \"tags\": 0, \"canCollideWith\": 0 },"
                + " { \"name\": \"bob\", \"type\": \"dynamic\", \"position\": [52, 50],"
                + " \"shape\": { \"kind\": \"circle\", \"radius\": 0.25 }, \"tags\": 0, \"canCollideWith\": 0 } ],"
                + " \"connectors\": [ { \"bodyA\": \"pivot\", \"bodyB\": \"bob\", \"stiffness\": 200, \"damping\": 1,"
                + " \"truncation\": { \"rule\": \"none\" }, \"collide\": false } ],"
                + " \"game\": { \"ship\": { \"position\": [0, 0] }, \"payload\": { \"position\": [10, 0] },"
                + " \"finishLine\": { \"start\": [90, -90], \"end\": [90, 90] },"
                + " \"walls\": { \"shapes\": [ { \"kind\": \"chain\", \"closed\": true, \"depth\": 1,"
                + " \"points\": [[-100, -100], [100, -100], [100, 100], [-100, 100]] } ] }, \"interludes\": [] } }";
        List<LevelDef> levels = List.of(SceneFiles.parseLevel("pendulum.json", text));
        GameSession original = new GameSession(levels, 0, SEED);
        for (int i = 0; i < 150; i++) {
            original.step(InputFrame.NONE);
        }
        GameSession resumed = GameSession.resume(levels, SEED, original.captureSession(), byIds(original.captureWorld()));
        for (int u = 151; u <= 300; u++) {
            original.step(InputFrame.NONE);
            resumed.step(InputFrame.NONE);
            assertEquals(original.stateHash(), resumed.stateHash(), "update " + u);
        }
    }

    @Test
    void aStateWhoseShipIdTheLevelUsesIsRejected() {
        GameSession original = new GameSession(LEVELS, 0, SEED);
        original.step(InputFrame.NONE);
        SessionState s = original.captureSession();
        SessionState bad = new SessionState(s.update(), s.levelIndex(), s.phase(), 0, s.payloadId(), s.debrisIds(),
                s.debrisBorn(),                s.ropeId(), s.ropeLength(), s.shipFrozen(), s.payloadFrozen(), s.crashSite(), s.winUpdate(), s.levelFuel(),
                s.totalFuel(), s.shownInterludes(), s.cameraCenter(), s.cameraTarget(), s.previousInput());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> GameSession.resume(LEVELS, SEED, bad, byIds(original.captureWorld())));
        assertTrue(e.getMessage().startsWith("ship body id 0 is taken"), e.getMessage());
    }

    /**
     * {@code state} rebuilt on the resumed session's own objects, looked up by id; user data and
     * callbacks come from the rebuilt bodies, as a trace reader does it.
     */
    static WorldStateSource byIds(WorldState state) {
        return (bodies, connectors) -> {
            List<BodyState> bodyStates = new ArrayList<>();
            for (BodyState b : state.dynamics().bodies()) {
                Body body = bodies.apply(b.body().id());
                assertNotNull(body, "no rebuilt body " + b.body().id());
                bodyStates.add(new BodyState(body, b.centerX(), b.centerY(), b.angle(), b.vx(), b.vy(), b.w(),
                        b.pendingForceX(), b.pendingForceY(), b.pendingTorque(), b.positionFrozen(), b.rotationFrozen(),
                        b.intangible(), b.tags(), b.canCollideWith(), body.userData(), body.callbacks(), b.asleep(),
                        b.stillTime()));
            }
            List<ConnectorState> connectorStates = new ArrayList<>();
            for (ConnectorState c : state.dynamics().connectors()) {
                Connector connector = connectors.apply(c.connector().id());
                assertNotNull(connector, "no rebuilt connector " + c.connector().id());
                connectorStates.add(new ConnectorState(connector, c.length(), c.tension()));
            }
            DynamicsState dynamics = new DynamicsState(bodyStates, connectorStates, state.dynamics().nextBodyId(),
                    state.dynamics().nextConnectorId(), JointsState.EMPTY);
            return new WorldState(dynamics, WarmStartState.of(state.contacts().points()), state.updateCount(),
                    state.timeBase(), state.timeBaseCount(), state.timeDeltaT(), state.stateHash(), state.config());
        };
    }
}
