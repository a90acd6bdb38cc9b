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
import spacetow.game.GameEvent;
import spacetow.game.SessionState;
import spacetow.input.InputFrame;

/**
 * What the recorder and the replayer drive: a game session or a plain engine scene, one update per
 * {@link #step}. Implementations add nothing to the simulation; they only read it.
 */
interface Simulation {
    /** "game" or "scene", as the run metadata names it. */
    String kind();

    /** The configuration the updates run with. */
    WorldConfig config();

    /** One update driven by {@code frame}; returns the game events it produced, in order (none for a plain scene). */
    List<GameEvent> step(InputFrame frame);

    /** The world at the end of the last update. */
    WorldSnapshot snapshot();

    /** The moving state of {@link #snapshot()}, copied into {@code into} without building a snapshot. */
    void readBodies(BodyStates into);

    /** The contact points of the last update's last iteration, in pair order (recorded with {@code --contacts}). */
    List<ContactPoint> contactPoints();

    /** The same points copied into {@code into}, without a list or a record per point (the recorder's, every update). */
    void readContactPoints(ContactPoints into);

    /** The state hash after the last update. */
    long stateHash();

    /** The role of body {@code id} in traces: "ship", "payload", "debris #2", a scene body's name. */
    String role(int id, int tags);

    /** The full engine state, for keyframes. */
    WorldState captureWorld();

    /** The game session's own state, for keyframes of game runs; empty for a plain scene. */
    Optional<SessionState> captureSession();

    /**
     * True when {@link #restore} can put a fresh simulation into the state of {@code keyframe}: a
     * plain scene always, a game only from a keyframe with a {@code session} object.
     */
    boolean canRestore(JsonNode keyframe);

    /**
     * Puts this simulation, freshly built from the same source, into the state of a
     * {@code /keyframes} message. Only called when {@link #canRestore(JsonNode)}.
     */
    void restore(JsonNode keyframe, String where);
}
