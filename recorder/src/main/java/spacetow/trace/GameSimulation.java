package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import crappy.world.WorldConfig;
import crappy.world.WorldSnapshot;
import crappy.world.WorldState;
import java.util.List;
import java.util.TreeMap;
import spacetow.game.GameSession;
import spacetow.game.Layer;
import spacetow.input.InputFrame;
import spacetow.level.EngineDefs;
import spacetow.level.LevelDef;

/**
 * One SpaceTow level played by a {@link GameSession}. Debris pieces are numbered in the order they
 * first appear (debris #0, #1, ...), which is id order, so the numbering is the same on every run.
 *
 * <p>A game session's own state (phase, rope, frozen flags, camera) is not part of the engine's
 * state, so keyframes of game traces are checked against a re-simulation rather than restored
 * ({@link #canRestore()} is false).
 */
final class GameSimulation implements Simulation {
    private final GameSession session;
    private final WorldConfig config;
    private final TreeMap<Integer, Integer> debrisNumbers = new TreeMap<>();

    GameSimulation(LevelDef level, long seed) {
        session = new GameSession(List.of(level), 0, seed);
        config = EngineDefs.worldConfig(level.scene().world());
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
    public List<? extends Record> step(InputFrame frame) {
        List<? extends Record> events = session.step(frame).stream().map(e -> (Record) e).toList();
        return events;
    }

    @Override
    public WorldSnapshot snapshot() {
        return session.snapshot();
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
    public boolean canRestore() {
        return false;
    }

    @Override
    public void restore(JsonNode world, String where) {
        throw new UnsupportedOperationException("game sessions are not restored from keyframes");
    }
}
