package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import crappy.dynamics.ContactPoint;
import crappy.dynamics.ContactPoints;
import crappy.world.BodyStates;
import crappy.world.WorldConfig;
import crappy.world.WorldSnapshot;
import crappy.world.WorldState;
import java.util.List;
import java.util.Optional;
import java.util.TreeMap;
import spacetow.game.GameEvent;
import spacetow.game.GameSession;
import spacetow.game.Layer;
import spacetow.game.SessionState;
import spacetow.input.InputFrame;
import spacetow.level.EngineDefs;
import spacetow.level.LevelDef;

/**
 * One SpaceTow level played by a {@link GameSession}. Debris pieces are numbered in the order they
 * first appear (debris #0, #1, ...), which is id order, so the numbering is the same on every run.
 *
 * <p>A game session's own state (phase, rope, frozen flags, camera) is not part of the engine's
 * state: keyframes carry it as their {@code session} object, and a keyframe without one (written
 * before keyframes had it) cannot be restored, only checked against a re-simulation.
 */
final class GameSimulation implements Simulation {
    private final LevelDef level;
    private final long seed;
    private GameSession session;
    private final WorldConfig config;
    private final TreeMap<Integer, Integer> debrisNumbers = new TreeMap<>();

    GameSimulation(LevelDef level, long seed) {
        this.level = level;
        this.seed = seed;
        session = new GameSession(List.of(level), 0, seed);
        config = EngineDefs.worldConfig(level.scene().world());
    }

    /** The session played now (a new one after {@link #restore}). */
    GameSession session() {
        return session;
    }

    @Override
    public String kind() {
        return "game";
    }

    @Override
    public WorldConfig config() {
        return config;
    }

    @Override
    public List<GameEvent> step(InputFrame frame) {
        return session.step(frame);
    }

    @Override
    public WorldSnapshot snapshot() {
        return session.snapshot();
    }

    @Override
    public void readBodies(BodyStates into) {
        session.readBodies(into);
    }

    @Override
    public List<ContactPoint> contactPoints() {
        return session.contactPoints();
    }

    @Override
    public void readContactPoints(ContactPoints into) {
        session.readContactPoints(into);
    }

    @Override
    public long stateHash() {
        return session.stateHash();
    }

    @Override
    public String role(int id, int tags) {
        Layer layer = Layer.ofTags(tags);
        if (layer == null) {
            return "scene #" + id;
        }
        return switch (layer) {
            case SHIP -> "ship";
            case PAYLOAD -> "payload";
            case DEBRIS -> "debris #" + debrisNumbers.computeIfAbsent(id, k -> debrisNumbers.size());
            default -> layer.name().toLowerCase(java.util.Locale.ROOT);
        };
    }

    @Override
    public WorldState captureWorld() {
        return session.captureWorld();
    }

    @Override
    public Optional<SessionState> captureSession() {
        return Optional.of(session.captureSession());
    }

    @Override
    public boolean canRestore(JsonNode keyframe) {
        JsonNode s = keyframe.get("session");
        return s != null && s.isObject();
    }

    /**
     * A new session resumed from the keyframe; debris numbering starts again from the debris in the
     * world, in id order, which is the order they first appeared in (debris never leaves the world).
     */
    @Override
    public void restore(JsonNode keyframe, String where) {
        SessionState state = SessionCodec.read(TraceJson.child(keyframe, "session", where), where + ".session");
        JsonNode world = TraceJson.child(keyframe, "world", where);
        try {
            session = GameSession.resume(List.of(level), seed, state,
                    (bodies, connectors) -> KeyframeCodec.read(world, bodies, connectors, where + ".world"));
        } catch (IllegalArgumentException e) {
            throw new TraceFormatException(where + ": " + e.getMessage(), e);
        }
        debrisNumbers.clear();
        for (int id : state.debrisIds()) {
            debrisNumbers.put(id, debrisNumbers.size());
        }
    }
}
