package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import crappy.dynamics.Body;
import crappy.dynamics.Connector;
import crappy.dynamics.ContactPoint;
import crappy.dynamics.ContactPoints;
import crappy.dynamics.Joint;
import crappy.world.BodyStates;
import crappy.world.World;
import crappy.world.WorldConfig;
import crappy.world.WorldSnapshot;
import crappy.world.WorldState;
import java.util.List;
import java.util.Optional;
import spacetow.game.GameEvent;
import spacetow.game.SessionState;
import spacetow.input.InputFrame;
import spacetow.level.SceneBuilder;
import spacetow.level.SceneDef;

/**
 * A plain engine scene, no game rules: every update is one {@code World.update()}; input frames
 * are ignored. All bodies and connectors come from the scene file, so a keyframe can be restored
 * onto a freshly built copy by id.
 */
final class SceneSimulation implements Simulation {
    private final SceneBuilder.BuiltScene built;
    private final World world;
    /** {@link #namesById()}, once made. */
    private String[] namesById;

    SceneSimulation(SceneDef scene, WorldConfig config) {
        built = SceneBuilder.build(scene);
        world = built.world();
        world.setConfig(config);
    }

    @Override
    public String kind() {
        return "scene";
    }

    @Override
    public WorldConfig config() {
        return world.config();
    }

    @Override
    public List<GameEvent> step(InputFrame frame) {
        world.update();
        return List.of();
    }

    @Override
    public WorldSnapshot snapshot() {
        return world.snapshot();
    }

    @Override
    public void readBodies(BodyStates into) {
        world.readBodies(into);
    }

    @Override
    public List<ContactPoint> contactPoints() {
        return world.contactPoints();
    }

    @Override
    public void readContactPoints(ContactPoints into) {
        world.readContactPoints(into);
    }

    @Override
    public long stateHash() {
        return world.stateHash();
    }

    /** The scene body's name, or "body #id" for an unnamed one. */
    @Override
    public String role(int id, int tags) {
        String[] names = namesById();
        String name = id >= 0 && id < names.length ? names[id] : null;
        return name != null ? name : "body #" + id;
    }

    /**
     * The names by body id, made on the first ask, so that naming every body of a scene (its
     * {@code /scene} message) is one pass over the names, not one per body. Were two names given
     * to one body, the first in the file's order would be its name, as a search of the names in
     * that order finds it.
     */
    private String[] namesById() {
        if (namesById == null) {
            int maxId = -1;
            for (Body b : built.named().values()) {
                maxId = Math.max(maxId, b.id());
            }
            String[] names = new String[maxId + 1];
            for (var entry : built.named().entrySet()) {
                int id = entry.getValue().id();
                if (names[id] == null) {
                    names[id] = entry.getKey();
                }
            }
            namesById = names;
        }
        return namesById;
    }

    @Override
    public WorldState captureWorld() {
        return world.capture();
    }

    @Override
    public Optional<SessionState> captureSession() {
        return Optional.empty();
    }

    @Override
    public boolean canRestore(JsonNode keyframe) {
        return true;
    }

    /**
     * Restores the keyframe onto the fresh build. A connector with an implicit natural length
     * measures it when it joins the world, in the recorded run at the start of update 1 from the
     * bodies' start poses, and the engine state does not hold natural lengths. So the fresh build
     * first runs its own update 1, where its connectors join and measure exactly as they did then;
     * the restore overwrites everything else that update changed.
     */
    @Override
    public void restore(JsonNode keyframe, String where) {
        if (world.updateCount() == 0) {
            world.update();
        }
        world.restore(KeyframeCodec.read(TraceJson.child(keyframe, "world", where), this::body, this::connector,
                this::joint, where + ".world"));
    }

    /** The body of {@code id}, or null: by index when the bodies are in id order from 0, as a built scene's are. */
    private Body body(int id) {
        List<Body> bodies = built.bodies();
        if (id >= 0 && id < bodies.size() && bodies.get(id).id() == id) {
            return bodies.get(id);
        }
        for (Body b : bodies) {
            if (b.id() == id) {
                return b;
            }
        }
        return null;
    }

    private Joint joint(int id) {
        for (Joint j : built.joints()) {
            if (j.id() == id) {
                return j;
            }
        }
        return null;
    }

    private Connector connector(int id) {
        for (Connector c : built.connectors()) {
            if (c.id() == id) {
                return c;
            }
        }
        return null;
    }
}
