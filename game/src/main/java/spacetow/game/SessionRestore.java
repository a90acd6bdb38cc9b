package spacetow.game;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.Connector;
import crappy.math.Vec2;
import crappy.world.WorldState;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;

/**
 * A game session's state taken and put back: as a plain value ({@link SessionState}), as an
 * in-process {@link Checkpoint}, and rebuilt in a new world for {@link GameSession#resume}. Reads
 * and writes the session's {@link PlayState}.
 *
 * <p>Ids. The engine gives out body and connector ids in creation order and never reuses one, and
 * a world state carries its next ids, so a restored world goes on giving out exactly the ids the
 * original did. A rebuild creates only the bodies and the rope the stored state names, each under
 * its recorded id ({@code World.addBodyWithId}); the ids of bodies that had left the original
 * world (earlier ships, payloads) are skipped, not used up by bodies that never join.
 */
final class SessionRestore {
    private SessionRestore() {
    }

    /** The game's own state after the last update. */
    static SessionState capture(PlayState s) {
        List<Integer> debris = new ArrayList<>(s.debrisBorn.keySet());
        List<Integer> born = new ArrayList<>(s.debrisBorn.values());
        return new SessionState(s.update, s.levelIndex, s.phase, idOf(s.ship), idOf(s.payload), debris, born,
                s.rope == null ? SessionState.NONE : s.rope.id(), s.rope == null ? Double.NaN : s.rope.naturalLength(),
                s.shipFrozen, s.payloadFrozen, s.crashSite, s.winUpdate, s.levelFuel, s.totalFuel,
                new ArrayList<>(s.shownInterludes), s.camera.center(), s.camera.target(), s.previous);
    }

    private static int idOf(Body body) {
        return body == null ? SessionState.NONE : body.id();
    }

    /** The whole session after the last update, for {@link #restore}; refused by the engine while bodies are queued. */
    static Checkpoint checkpoint(GameSession owner, PlayState s) {
        WorldState worldState = s.world.capture();
        return new Checkpoint(owner, s.world, worldState, capture(s), s.events.size());
    }

    /** Puts the session back to {@code checkpoint}, which it took; later events are forgotten. */
    static void restore(PlayState s, Checkpoint checkpoint) {
        s.levelIndex = checkpoint.session.levelIndex();
        s.level = s.levels.get(s.levelIndex);
        s.world = checkpoint.world;
        s.world.restore(checkpoint.worldState);
        apply(s, checkpoint.session);
        s.events.truncate(checkpoint.eventCount);
    }

    /**
     * Rebuilds the level of {@code state} in a new world with the game's bodies and rope under their
     * recorded ids, restores the engine state onto them, then the game state. Reads the level
     * definition, {@code state} and {@code source}; writes the whole session.
     */
    static void rebuild(PlayState s, ContactRules rules, SessionState state, WorldStateSource source) {
        s.levelIndex = state.levelIndex();
        s.level = s.levels.get(s.levelIndex);
        LevelBodies.LevelWorld built = LevelBodies.build(s.level);
        s.world = built.world();
        s.world.setStageSkipping(s.stageSkipping);
        if (!built.connectors().isEmpty()) {
            // A level connector with an implicit natural length measures it when it joins the world,
            // originally in the level's first update from the start poses; the engine state does not
            // hold natural lengths. So the rebuilt level runs its own first update, where its
            // connectors join and measure exactly as they did then; the restore overwrites the rest.
            s.world.update();
        }
        // TreeMaps: bodies must be created in ascending id order (an id below one given out is taken).
        TreeMap<Integer, Body> bodies = new TreeMap<>();
        for (Body body : built.bodies()) {
            bodies.put(body.id(), body);
        }
        for (Map.Entry<Integer, Layer> entry : gameBodies(state).entrySet()) {
            bodies.put(entry.getKey(), recreate(s, rules, entry.getValue(), entry.getKey(), highest(bodies)));
        }
        TreeMap<Integer, Connector> connectors = new TreeMap<>();
        for (Connector connector : built.connectors()) {
            connectors.put(connector.id(), connector);
        }
        if (state.ropeId() != SessionState.NONE) {
            connectors.put(state.ropeId(), recreateRope(s, state, bodies, highest(connectors)));
        }
        s.world.restore(source.resolve(bodies::get, connectors::get));
        apply(s, state);
    }

    /** The ship, payload and debris ids of {@code state} with their layers, ascending. */
    private static TreeMap<Integer, Layer> gameBodies(SessionState state) {
        TreeMap<Integer, Layer> wanted = new TreeMap<>();
        putId(wanted, state.shipId(), Layer.SHIP);
        putId(wanted, state.payloadId(), Layer.PAYLOAD);
        for (int id : state.debrisIds()) {
            putId(wanted, id, Layer.DEBRIS);
        }
        return wanted;
    }

    private static void putId(TreeMap<Integer, Layer> wanted, int id, Layer layer) {
        if (id == SessionState.NONE) {
            return;
        }
        Layer before = wanted.put(id, layer);
        if (before != null) {
            throw new IllegalArgumentException("body id " + id + " is given as both " + before + " and " + layer);
        }
    }

    private static int highest(TreeMap<Integer, ?> byId) {
        return byId.isEmpty() ? -1 : byId.lastKey();
    }

    /**
     * A new body of {@code layer} with id {@code id}, above {@code highest}, the highest id created
     * so far. A debris piece's pose and motion are placeholders: the restore sets them.
     */
    private static Body recreate(PlayState s, ContactRules rules, Layer layer, int id, int highest) {
        if (id <= highest) {
            throw new IllegalArgumentException(layer.name().toLowerCase(Locale.ROOT) + " body id " + id
                    + " is taken: the level and the lower game ids already use ids up to " + highest);
        }
        BodyDef def = switch (layer) {
            case SHIP -> LevelBodies.ship(s.level);
            case PAYLOAD -> LevelBodies.payload(s.level);
            default -> LevelBodies.debris(Vec2.ZERO, 0.0, Vec2.ZERO, 0.0);
        };
        Body body = s.world.addBodyWithId(id, def);
        return switch (layer) {
            case SHIP -> rules.asShip(body);
            case PAYLOAD -> rules.asPayload(body);
            default -> body;
        };
    }

    /** The rope of {@code state} between the rebuilt ship and payload, with its recorded id and natural length. */
    private static Connector recreateRope(PlayState s, SessionState state, Map<Integer, Body> bodies, int highest) {
        Body ship = bodies.get(state.shipId());
        Body payload = bodies.get(state.payloadId());
        if (ship == null || payload == null) {
            throw new IllegalArgumentException("ropeId " + state.ropeId() + " needs a ship and a payload, but shipId is "
                    + state.shipId() + " and payloadId " + state.payloadId());
        }
        double length = state.ropeLength();
        if (!(length > 0.0) || !Double.isFinite(length)) {
            throw new IllegalArgumentException("ropeLength must be finite and > 0 with a rope but was " + length);
        }
        if (state.ropeId() <= highest) {
            throw new IllegalArgumentException("ropeId " + state.ropeId()
                    + " is taken: the level already uses connector ids up to " + highest);
        }
        return s.world.addConnectorWithId(state.ropeId(), LevelBodies.rope(ship, payload, length));
    }

    /** Sets the game state from {@code state}; the world must already hold its engine state. */
    private static void apply(PlayState s, SessionState state) {
        s.ship = state.shipId() == SessionState.NONE ? null : s.world.body(state.shipId());
        s.payload = state.payloadId() == SessionState.NONE ? null : s.world.body(state.payloadId());
        s.rope = state.ropeId() == SessionState.NONE ? null : connector(s, state.ropeId());
        s.shipFrozen = state.shipFrozen();
        s.payloadFrozen = state.payloadFrozen();
        s.phase = state.phase();
        s.crashSite = state.crashSite();
        s.winUpdate = state.winUpdate();
        s.levelFuel = state.levelFuel();
        s.totalFuel = state.totalFuel();
        s.shownInterludes.clear();
        s.shownInterludes.addAll(state.shownInterludes());
        s.debrisBorn.clear();
        for (int i = 0; i < state.debrisIds().size(); i++) {
            s.debrisBorn.put(state.debrisIds().get(i), state.debrisBorn().get(i));
        }
        s.camera = new Camera(state.cameraCenter());
        s.camera.snapTo(state.cameraCenter(), state.cameraTarget());
        s.previous = state.previousInput();
        s.update = state.update();
    }

    private static Connector connector(PlayState s, int id) {
        for (Connector connector : s.world.connectors()) {
            if (connector.id() == id) {
                return connector;
            }
        }
        throw new IllegalArgumentException("ropeId " + id + " names no connector in the world after update "
                + s.world.updateCount());
    }
}
