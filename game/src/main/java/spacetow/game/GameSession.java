package spacetow.game;

import crappy.dynamics.Body;
import crappy.dynamics.BodyView;
import crappy.dynamics.ContactPoint;
import crappy.dynamics.ContactPoints;
import crappy.math.Vec2;
import crappy.world.BodyStates;
import crappy.world.WorldSnapshot;
import crappy.world.WorldState;
import java.util.List;
import java.util.Locale;
import spacetow.input.InputFrame;
import spacetow.level.InterludeDef;
import spacetow.level.LevelDef;

/**
 * The whole game minus drawing and sound: one {@link #step(InputFrame)} per update. The frame is
 * the only input; everything else (levels, seed) is fixed at creation, so the same frames give
 * bit-identical states and events (docs/game-rules.md describes the rules).
 *
 * <p>A session is three rooms over one {@link PlayState}: the play loop ({@link PlayLoop}: the
 * stages of an update and the level life cycle), the contact rules ({@link ContactRules}: crashes,
 * hits and the win, called from the engine's callbacks) and the snapshot and restore
 * ({@link SessionRestore}). This class is their public face: it creates, steps, captures and
 * restores, and reads the state out.
 */
public final class GameSession {
    private final PlayState s;
    private final ContactRules rules;
    private final PlayLoop loop;

    /**
     * A session playing {@code levels} in order from {@code first} (0-based).
     *
     * @param seed seeds the debris; recorded with traces
     */
    public GameSession(List<LevelDef> levels, int first, long seed) {
        this(checked(levels, first, "first level"), seed);
        loop.startLevel(first);
    }

    private GameSession(List<LevelDef> levels, long seed) {
        s = new PlayState(levels, seed);
        rules = new ContactRules(s);
        loop = new PlayLoop(s, rules);
    }

    private static List<LevelDef> checked(List<LevelDef> levels, int index, String what) {
        if (levels.isEmpty()) {
            throw new IllegalArgumentException("a game session needs at least one level");
        }
        if (index < 0 || index >= levels.size()) {
            throw new IllegalArgumentException(what + " must be from 1 to " + levels.size() + " but was " + (index + 1));
        }
        return levels;
    }

    /**
     * A session continuing, possibly in another process, from the update where {@code state} and
     * the engine state {@code world} were captured ({@link #captureSession()}, {@link #captureWorld()}),
     * with the same levels and seed as the original: stepped with the same frames from there, it
     * gives exactly the original's states, events and body and connector ids. Its {@link #events()}
     * start at the resume.
     *
     * <p>The current level's world is rebuilt from its definition, the ship, payload, debris and
     * rope are created again under their recorded ids, and then the engine state is restored onto
     * them.
     */
    public static GameSession resume(List<LevelDef> levels, long seed, SessionState state, WorldStateSource world) {
        GameSession session = new GameSession(checked(levels, state.levelIndex(), "levelIndex"), seed);
        SessionRestore.rebuild(session.s, session.rules, state, world);
        return session;
    }

    /**
     * One update (the order of its stages: {@link PlayLoop#step}). Reads {@code frame} and the game
     * state; writes the world, the game state, the camera and the events. Returns the events of this
     * update, in the order they happened, stamped with the update's number: the 0-based index of
     * the frame being applied.
     */
    public List<GameEvent> step(InputFrame frame) {
        return loop.step(frame);
    }

    /**
     * Whether the worlds of this session skip stages a scene does not need (on by default). Turning
     * it off exists only to measure what the skipping saves (docs/accuracy.md); results are
     * bit-identical either way.
     */
    public void setStageSkipping(boolean enabled) {
        s.stageSkipping = enabled;
        s.world.setStageSkipping(enabled);
    }

    // ---- snapshot and restore ----

    /** The world as it was at the end of the last update. */
    public WorldSnapshot snapshot() {
        return s.world.snapshot();
    }

    /** The moving state of {@link #snapshot()}, copied into {@code into} ({@link crappy.world.World#readBodies}). */
    public void readBodies(BodyStates into) {
        s.world.readBodies(into);
    }

    /** The contact points of the last update's last iteration, in pair order, for traces that record contacts. */
    public List<ContactPoint> contactPoints() {
        return s.world.contactPoints();
    }

    /** The same points copied into {@code into} ({@link crappy.world.World#readContactPoints}), for every update's trace. */
    public void readContactPoints(ContactPoints into) {
        s.world.readContactPoints(into);
    }

    /** The world's full state after the last update (every body, connector and contact), for trace keyframes. */
    public WorldState captureWorld() {
        return s.world.capture();
    }

    /**
     * The game's own state after the last update, as a plain value; with {@link #captureWorld()}
     * of the same update it is all {@link #resume} needs.
     */
    public SessionState captureSession() {
        return SessionRestore.capture(s);
    }

    /**
     * The whole session state after the last update, world and game rules alike, so that a replay
     * can seek back to it with {@link #restore}. Refused (IllegalStateException from the engine)
     * while bodies are still queued to join the world: before the first update and in the update
     * that starts a new level.
     */
    public Checkpoint capture() {
        return SessionRestore.checkpoint(this, s);
    }

    /** Puts the session back to {@code checkpoint}; later events are forgotten. */
    public void restore(Checkpoint checkpoint) {
        if (checkpoint.owner != this) {
            throw new IllegalArgumentException("checkpoint of update " + checkpoint.update()
                    + " belongs to another game session");
        }
        SessionRestore.restore(s, checkpoint);
    }

    // ---- read-only state ----

    /** Updates done so far (the number the next update's events will carry). */
    public int updates() {
        return s.update;
    }

    public long seed() {
        return s.seed;
    }

    public Phase phase() {
        return s.phase;
    }

    public LevelDef level() {
        return s.level;
    }

    /** 0-based index of the current level in the session's level list. */
    public int levelIndex() {
        return s.levelIndex;
    }

    /** Every event so far, in order. */
    public List<GameEvent> events() {
        return s.events.all();
    }

    /** The engine's state hash after the last update (FNV-1a 64 over every body's state in id order). */
    public long stateHash() {
        return s.world.stateHash();
    }

    /** The ship, or null while destroyed. */
    public BodyView ship() {
        return s.ship == null ? null : s.ship.view();
    }

    /** The payload, or null while destroyed. */
    public BodyView payload() {
        return s.payload == null ? null : s.payload.view();
    }

    public boolean isTowing() {
        return s.rope != null;
    }

    public boolean isShipFrozen() {
        return s.shipFrozen;
    }

    public boolean isPayloadFrozen() {
        return s.payloadFrozen;
    }

    /** Thrust impulse used in the current level. */
    public double levelFuelUsed() {
        return s.levelFuel;
    }

    /** Thrust impulse used over the whole session. */
    public double fuelUsed() {
        return s.totalFuel;
    }

    public Vec2 cameraCenter() {
        return s.camera.center();
    }

    public CameraTarget cameraTarget() {
        return s.camera.target();
    }

    /** The interlude whose region the ship is in, once shown, for the HUD; null when none. */
    public InterludeDef currentInterlude() {
        if (s.ship == null) {
            return null;
        }
        Vec2 at = s.ship.centerOfMass();
        for (InterludeDef interlude : s.level.interludes()) {
            if (s.shownInterludes.contains(interlude.id()) && interlude.region().contains(at)) {
                return interlude;
            }
        }
        return null;
    }

    /**
     * What body {@code id} of the current world is in the game: {@code ship}, {@code payload},
     * {@code walls}, {@code finish_line}, {@code debris}, or {@code scene} for a level's own
     * bodies; null when there is no such body. Recorders use this to name bodies by role.
     */
    public String roleOf(int id) {
        for (Body body : s.world.bodies()) {
            if (body.id() == id) {
                return body.userData() instanceof Layer layer ? layer.name().toLowerCase(Locale.ROOT) : "scene";
            }
        }
        return null;
    }
}
