package spacetow.game;

import crappy.dynamics.Body;
import crappy.dynamics.BodyCallbacks;
import crappy.dynamics.BodyView;
import crappy.dynamics.Connector;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.Truncation;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldSnapshot;
import crappy.world.WorldState;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import spacetow.input.InputFrame;
import spacetow.level.InterludeDef;
import spacetow.level.LevelDef;

/**
 * The whole game minus drawing and sound: one {@link #step(InputFrame)} per update. The frame is
 * the only input; everything else (levels, seed) is fixed at creation, so the same frames give
 * bit-identical states and events (docs/game-rules.md describes the rules).
 *
 * <p>One update, in order: {@link #applyInput} (the single point where input enters: unfreeze,
 * torque, thrust, tow, respawn) → {@code World.update()} (during which the ship's and payload's
 * callbacks decide crashes, hits and the win) → {@link #showInterludes} → {@link #advanceLevel}
 * → {@link #moveCamera}. Events are stamped with the update's number: the 0-based index of the
 * frame being applied.
 */
public final class GameSession {
    private final List<LevelDef> levels;
    private final long seed;
    private final List<GameEvent> events = new ArrayList<>();
    private final List<GameEvent> stepEvents = new ArrayList<>();

    private int levelIndex;
    private LevelDef level;
    private World world;
    private Body ship;
    private Body payload;
    private Connector rope;
    private boolean shipFrozen;
    private boolean payloadFrozen;
    private Phase phase;
    private Vec2 crashSite;
    private int winUpdate;
    private double levelFuel;
    private double totalFuel;
    private final Set<String> shownInterludes = new LinkedHashSet<>();
    private Camera camera;
    private InputFrame previous = InputFrame.NONE;
    private int update;
    private boolean stageSkipping = true;

    /**
     * A session playing {@code levels} in order from {@code first} (0-based).
     *
     * @param seed seeds the debris; recorded with traces
     */
    public GameSession(List<LevelDef> levels, int first, long seed) {
        this(checked(levels, first, "first level"), seed);
        startLevel(first);
    }

    private GameSession(List<LevelDef> levels, long seed) {
        this.levels = List.copyOf(levels);
        this.seed = seed;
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
     * gives exactly the original's states and events. Its {@link #events()} start at the resume.
     *
     * <p>The current level's world is rebuilt from its definition, the ship, payload, debris and
     * rope are created again with their recorded ids, and then the engine state is restored onto
     * them.
     */
    public static GameSession resume(List<LevelDef> levels, long seed, SessionState state, WorldStateSource world) {
        GameSession session = new GameSession(checked(levels, state.levelIndex(), "levelIndex"), seed);
        session.rebuild(state, world);
        return session;
    }

    /**
     * One update. Reads {@code frame} and the game state; writes the world, the game state, the
     * camera and the events. Returns the events of this update, in the order they happened.
     */
    public List<GameEvent> step(InputFrame frame) {
        stepEvents.clear();
        applyInput(frame);
        world.update();
        showInterludes();
        advanceLevel();
        moveCamera();
        previous = frame;
        update++;
        return List.copyOf(stepEvents);
    }

    // ---- stages ----

    /** Input enters here and nowhere else. Reads the frame and the previous one; writes forces, freezing, rope, respawn. */
    private void applyInput(InputFrame frame) {
        if (phase == Phase.CRASHED && frame.anyKey() && !previous.anyKey()) {
            respawn();
            return;
        }
        if (phase != Phase.PLAYING) {
            return;
        }
        if (shipFrozen && frame.directional()) {
            shipFrozen = false;
            ship.setPositionFrozen(false);
            ship.setRotationFrozen(false);
            emit(new GameEvent.Unfrozen(update, Role.SHIP));
        }
        if (!shipFrozen) {
            steer(frame);
        }
        if (frame.tow() && rope == null) {
            tryAttachRope();
        }
    }

    /** Torque for left/right (left anticlockwise), thrust along the heading; thrust impulse counts as fuel. */
    private void steer(InputFrame frame) {
        double torque = (frame.left() ? Rules.TURN_TORQUE : 0.0) - (frame.right() ? Rules.TURN_TORQUE : 0.0);
        // The optional flight assist: a torque against the spin, -c·I·ω, so that without the keys
        // ω falls by the factor (1 - c·deltaT) each update (exactly so when nothing else turns the ship).
        double damping = level().shipAngularDamping();
        if (damping > 0.0) {
            torque -= damping * ship.inertia() * ship.angularVelocity();
        }
        if (torque != 0.0) {
            ship.applyTorque(torque);
        }
        if (frame.thrust()) {
            Vec2 heading = ship.transform().rotation().yAxis();
            ship.applyForce(heading.x() * Rules.THRUST_FORCE, heading.y() * Rules.THRUST_FORCE);
            // The force acts for the whole update, so its impulse is F·deltaT exactly.
            double impulse = Rules.THRUST_FORCE * world.config().deltaT();
            levelFuel += impulse;
            totalFuel += impulse;
            emit(new GameEvent.FuelUsed(update, impulse, levelFuel));
        }
    }

    /** Attaches the rope when the ship's tow anchor is within range of the payload's centre. */
    private void tryAttachRope() {
        Vec2 anchor = ship.transform().apply(Rules.TOW_ANCHOR);
        Vec2 center = payload.centerOfMass();
        double distance = anchor.distance(center);
        if (distance > Rules.TOW_RANGE) {
            return;
        }
        rope = world.addConnector(ropeDef(ConnectorDef.IMPLICIT_LENGTH));
        emit(new GameEvent.TowAttached(update, anchor, center, distance));
        unfreezePayload();
    }

    /**
     * The tow rope between the ship's tow anchor and the payload's centroid. Attached in play, its
     * natural length is implicit (measured when it joins the world); rebuilt, it is the recorded one.
     */
    private ConnectorDef ropeDef(double naturalLength) {
        Vec2 payloadCentroid = payload.shape().massProperties(1.0).centroid();
        return new ConnectorDef(ship, Rules.TOW_ANCHOR, payload, payloadCentroid, naturalLength,
                Rules.ROPE_STIFFNESS, Rules.ROPE_DAMPING,
                Truncation.partialTanh(Rules.ROPE_LIMIT, Rules.ROPE_SAFE_PROPORTION), false);
    }

    /** Shows each interlude the first time the ship's centre is inside its region. */
    private void showInterludes() {
        if (ship == null || phase != Phase.PLAYING) {
            return;
        }
        Vec2 at = ship.centerOfMass();
        for (InterludeDef interlude : level.interludes()) {
            if (!shownInterludes.contains(interlude.id()) && interlude.region().contains(at)) {
                shownInterludes.add(interlude.id());
                emit(new GameEvent.InterludeShown(update, interlude.id()));
            }
        }
    }

    /** After the win, waits {@link Rules#WIN_HOLD_UPDATES}, then completes the level and starts the next. */
    private void advanceLevel() {
        if (phase != Phase.WON || update - winUpdate < Rules.WIN_HOLD_UPDATES) {
            return;
        }
        emit(new GameEvent.LevelComplete(update, level.id(), levelFuel));
        if (levelIndex + 1 < levels.size()) {
            startLevel(levelIndex + 1);
        } else {
            phase = Phase.COMPLETE;
            emit(new GameEvent.GameComplete(update));
        }
    }

    /** Follows the ship, the crash site, or the payload after the win; never leaves finite values. */
    private void moveCamera() {
        Vec2 fallback = level.ship().position();
        switch (phase) {
            case PLAYING -> camera.follow(CameraTarget.SHIP, ship == null ? null : ship.centerOfMass(), fallback);
            case CRASHED -> camera.follow(CameraTarget.CRASH_SITE, crashSite, fallback);
            default -> camera.follow(CameraTarget.PAYLOAD, payload == null ? crashSite : payload.centerOfMass(), fallback);
        }
    }

    // ---- level life cycle ----

    private void startLevel(int index) {
        levelIndex = index;
        level = levels.get(index);
        world = LevelBodies.world(level);
        world.setStageSkipping(stageSkipping);
        rope = null;
        phase = Phase.PLAYING;
        crashSite = null;
        levelFuel = 0.0;
        shownInterludes.clear();
        spawnShipAndPayload();
        camera = new Camera(level.ship().position());
        emit(new GameEvent.LevelStarted(update, level.id()));
    }

    private void spawnShipAndPayload() {
        ship = newShip();
        payload = newPayload();
        shipFrozen = true;
        payloadFrozen = true;
    }

    /** A ship at the level's start whose contacts go to the ship rules. */
    private Body newShip() {
        Body newShip = LevelBodies.ship(world, level);
        newShip.setCallbacks(new BodyCallbacks() {
            @Override
            public void collidedWith(BodyView other) {
                shipTouched(newShip, other);
            }
        });
        return newShip;
    }

    /** A payload at the level's start whose contacts go to the payload rules. */
    private Body newPayload() {
        Body newPayload = LevelBodies.payload(world, level);
        newPayload.setCallbacks(new BodyCallbacks() {
            @Override
            public void collidedWith(BodyView other) {
                payloadTouched(newPayload, other);
            }
        });
        return newPayload;
    }

    private void respawn() {
        if (ship != null) {
            world.removeBody(ship);
        }
        if (payload != null) {
            world.removeBody(payload);
        }
        rope = null;
        spawnShipAndPayload();
        phase = Phase.PLAYING;
        crashSite = null;
        emit(new GameEvent.Respawn(update));
    }

    // ---- contact rules (called from the engine's callbacks, in body id order) ----

    private void shipTouched(Body self, BodyView other) {
        if (self != ship || !(phase == Phase.PLAYING || phase == Phase.CRASHED)) {
            return;
        }
        Layer layer = Layer.ofTags(other.tags());
        if (layer == Layer.PAYLOAD && payloadFrozen) {
            unfreezePayload();
        }
        if (layer == Layer.WALLS || layer == Layer.PAYLOAD) {
            crash(Role.SHIP, layer);
        }
    }

    private void payloadTouched(Body self, BodyView other) {
        if (self != payload) {
            return;
        }
        Layer layer = Layer.ofTags(other.tags());
        if (layer == Layer.SHIP && payloadFrozen) {
            unfreezePayload();
        } else if (layer == Layer.FINISH_LINE && phase == Phase.PLAYING) {
            win();
        } else if (layer == Layer.WALLS && (phase == Phase.PLAYING || phase == Phase.CRASHED)) {
            crash(Role.PAYLOAD, layer);
        }
    }

    private void unfreezePayload() {
        if (payloadFrozen) {
            payloadFrozen = false;
            payload.setPositionFrozen(false);
            payload.setRotationFrozen(false);
            emit(new GameEvent.Unfrozen(update, Role.PAYLOAD));
        }
    }

    private void crash(Role role, Layer hit) {
        Body body = role == Role.SHIP ? ship : payload;
        Vec2 where = body.centerOfMass();
        breakRope(role == Role.SHIP ? TowBreak.SHIP_CRASHED : TowBreak.PAYLOAD_CRASHED);
        emit(new GameEvent.Crash(update, role, where, hit));
        Vec2 velocity = body.velocity();
        world.removeBody(body);
        if (role == Role.SHIP) {
            ship = null;
        } else {
            payload = null;
        }
        spawnDebris(role, where, velocity);
        if (phase == Phase.PLAYING) {
            phase = Phase.CRASHED;
            crashSite = where;
        }
    }

    private void win() {
        phase = Phase.WON;
        winUpdate = update;
        emit(new GameEvent.Win(update, payload.centerOfMass()));
        breakRope(TowBreak.LEVEL_WON);
    }

    private void breakRope(TowBreak reason) {
        if (rope != null) {
            world.removeConnector(rope);
            rope = null;
            emit(new GameEvent.TowBroken(update, reason));
        }
    }

    /** Cosmetic wreckage: positions, velocities and spins drawn from a generator seeded by session seed, update and role. */
    private void spawnDebris(Role from, Vec2 where, Vec2 velocity) {
        long debrisSeed = SplitMix64.mix(seed ^ SplitMix64.mix(((long) update << 1) | from.ordinal()));
        SplitMix64 random = new SplitMix64(debrisSeed);
        for (int i = 0; i < Rules.DEBRIS_PIECES; i++) {
            double direction = random.between(0.0, DMath.TWO_PI);
            double spread = random.between(0.0, Rules.DEBRIS_SCATTER);
            double speed = random.between(0.2, 1.0) * Rules.DEBRIS_SPEED;
            Vec2 unit = Vec2.fromAngle(direction);
            LevelBodies.debris(world, where.plus(unit.times(spread)), random.between(0.0, DMath.TWO_PI),
                    velocity.times(0.5).plus(unit.times(speed)), random.between(-1.0, 1.0) * Rules.DEBRIS_SPIN);
        }
        emit(new GameEvent.DebrisSpawned(update, from, Rules.DEBRIS_PIECES, debrisSeed));
    }

    private void emit(GameEvent event) {
        events.add(event);
        stepEvents.add(event);
    }

    /**
     * Whether the worlds of this session skip stages a scene does not need (on by default). Turning
     * it off exists only to measure what the skipping saves (docs/accuracy.md); results are
     * bit-identical either way.
     */
    public void setStageSkipping(boolean enabled) {
        stageSkipping = enabled;
        world.setStageSkipping(enabled);
    }

    // ---- read-only state ----

    /** Updates done so far (the number the next update's events will carry). */
    public int updates() {
        return update;
    }

    public long seed() {
        return seed;
    }

    public Phase phase() {
        return phase;
    }

    public LevelDef level() {
        return level;
    }

    /** 0-based index of the current level in the session's level list. */
    public int levelIndex() {
        return levelIndex;
    }

    /** Every event so far, in order. */
    public List<GameEvent> events() {
        return List.copyOf(events);
    }

    /** The world as it was at the end of the last update. */
    public WorldSnapshot snapshot() {
        return world.snapshot();
    }

    /** The world's full state after the last update (every body, connector and contact), for trace keyframes. */
    public WorldState captureWorld() {
        return world.capture();
    }

    /**
     * The game's own state after the last update, as a plain value; with {@link #captureWorld()}
     * of the same update it is all {@link #resume} needs.
     */
    public SessionState captureSession() {
        List<Integer> debris = new ArrayList<>();
        for (Body body : world.bodies()) {
            if (body.userData() == Layer.DEBRIS) {
                debris.add(body.id());
            }
        }
        return new SessionState(update, levelIndex, phase, idOf(ship), idOf(payload), debris,
                rope == null ? SessionState.NONE : rope.id(), rope == null ? Double.NaN : rope.naturalLength(), shipFrozen, payloadFrozen, crashSite, winUpdate,
                levelFuel, totalFuel, new ArrayList<>(shownInterludes), camera.center(), camera.target(), previous);
    }

    private static int idOf(Body body) {
        return body == null ? SessionState.NONE : body.id();
    }

    /**
     * The whole session state after the last update, world and game rules alike, so that a replay
     * can seek back to it with {@link #restore}. Refused (IllegalStateException from the engine)
     * while bodies are still queued to join the world: before the first update and in the update
     * that starts a new level.
     */
    public Checkpoint capture() {
        WorldState worldState = world.capture();
        return new Checkpoint(this, world, worldState, captureSession(), events.size());
    }

    /** Puts the session back to {@code checkpoint}; later events are forgotten. */
    public void restore(Checkpoint checkpoint) {
        if (checkpoint.owner != this) {
            throw new IllegalArgumentException("checkpoint of update " + checkpoint.update()
                    + " belongs to another game session");
        }
        levelIndex = checkpoint.session.levelIndex();
        level = levels.get(levelIndex);
        world = checkpoint.world;
        world.restore(checkpoint.worldState);
        apply(checkpoint.session);
        events.subList(checkpoint.eventCount, events.size()).clear();
    }

    /**
     * Rebuilds the level of {@code state} in a new world with the game's bodies and rope under their
     * recorded ids, restores the engine state onto them, then the game state. Reads the level
     * definition, {@code state} and {@code source}; writes the whole session.
     */
    private void rebuild(SessionState state, WorldStateSource source) {
        levelIndex = state.levelIndex();
        level = levels.get(levelIndex);
        LevelBodies.LevelWorld built = LevelBodies.build(level);
        world = built.world();
        world.setStageSkipping(stageSkipping);
        if (!built.connectors().isEmpty()) {
            // A level connector with an implicit natural length measures it when it joins the world,
            // originally in the level's first update from the start poses; the engine state does not
            // hold natural lengths. So the rebuilt level runs its own first update, where its
            // connectors join and measure exactly as they did then; the restore overwrites the rest.
            world.update();
        }
        // TreeMaps: the game's bodies must be created in ascending id order (ids are given out in creation order).
        TreeMap<Integer, Body> bodies = new TreeMap<>();
        for (Body body : built.bodies()) {
            bodies.put(body.id(), body);
        }
        TreeMap<Integer, Layer> wanted = new TreeMap<>();
        putId(wanted, state.shipId(), Layer.SHIP);
        putId(wanted, state.payloadId(), Layer.PAYLOAD);
        for (int id : state.debrisIds()) {
            putId(wanted, id, Layer.DEBRIS);
        }
        for (Map.Entry<Integer, Layer> entry : wanted.entrySet()) {
            bodies.put(entry.getKey(), recreate(entry.getValue(), entry.getKey()));
        }
        TreeMap<Integer, Connector> connectors = new TreeMap<>();
        for (Connector connector : built.connectors()) {
            connectors.put(connector.id(), connector);
        }
        if (state.ropeId() != SessionState.NONE) {
            ship = bodies.get(state.shipId());
            payload = bodies.get(state.payloadId());
            if (ship == null || payload == null) {
                throw new IllegalArgumentException("ropeId " + state.ropeId() + " needs a ship and a payload, but shipId is "
                        + state.shipId() + " and payloadId " + state.payloadId());
            }
            connectors.put(state.ropeId(), recreateRope(state.ropeId(), state.ropeLength()));
        }
        world.restore(source.resolve(bodies::get, connectors::get));
        apply(state);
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

    /**
     * A new body of {@code layer} with id {@code id}. Ids are handed out in creation order and are
     * never reused, so the ids of bodies that had left the original world are used up by creating
     * bodies that never join this one (the restore drops everything still queued).
     */
    private Body recreate(Layer layer, int id) {
        Body body;
        do {
            body = switch (layer) {
                case SHIP -> newShip();
                case PAYLOAD -> newPayload();
                default -> LevelBodies.debris(world, Vec2.ZERO, 0.0, Vec2.ZERO, 0.0);
            };
        } while (body.id() < id);
        if (body.id() != id) {
            throw new IllegalArgumentException(layer.name().toLowerCase(Locale.ROOT) + " body id " + id
                    + " is taken: the level and the lower game ids already use ids up to " + (body.id() - 1));
        }
        return body;
    }

    /** A new rope of natural length {@code length} between the rebuilt ship and payload with id {@code id}, used-up ids skipped as for bodies. */
    private Connector recreateRope(int id, double length) {
        if (!(length > 0.0) || !Double.isFinite(length)) {
            throw new IllegalArgumentException("ropeLength must be finite and > 0 with a rope but was " + length);
        }
        Connector connector;
        do {
            connector = world.addConnector(ropeDef(length));
        } while (connector.id() < id);
        if (connector.id() != id) {
            throw new IllegalArgumentException("ropeId " + id + " is taken: the level already uses connector ids up to "
                    + (connector.id() - 1));
        }
        return connector;
    }

    /** Sets the game state from {@code state}; the world must already hold its engine state. */
    private void apply(SessionState state) {
        ship = state.shipId() == SessionState.NONE ? null : world.body(state.shipId());
        payload = state.payloadId() == SessionState.NONE ? null : world.body(state.payloadId());
        rope = state.ropeId() == SessionState.NONE ? null : connector(state.ropeId());
        shipFrozen = state.shipFrozen();
        payloadFrozen = state.payloadFrozen();
        phase = state.phase();
        crashSite = state.crashSite();
        winUpdate = state.winUpdate();
        levelFuel = state.levelFuel();
        totalFuel = state.totalFuel();
        shownInterludes.clear();
        shownInterludes.addAll(state.shownInterludes());
        camera = new Camera(state.cameraCenter());
        camera.snapTo(state.cameraCenter(), state.cameraTarget());
        previous = state.previousInput();
        update = state.update();
    }

    private Connector connector(int id) {
        for (Connector connector : world.connectors()) {
            if (connector.id() == id) {
                return connector;
            }
        }
        throw new IllegalArgumentException("ropeId " + id + " names no connector in the world after update " + world.updateCount());
    }

    /** The engine's state hash after the last update (FNV-1a 64 over every body's state in id order). */
    public long stateHash() {
        return world.stateHash();
    }

    /** The ship, or null while destroyed. */
    public BodyView ship() {
        return ship == null ? null : ship.view();
    }

    /** The payload, or null while destroyed. */
    public BodyView payload() {
        return payload == null ? null : payload.view();
    }

    public boolean isTowing() {
        return rope != null;
    }

    public boolean isShipFrozen() {
        return shipFrozen;
    }

    public boolean isPayloadFrozen() {
        return payloadFrozen;
    }

    /** Thrust impulse used in the current level. */
    public double levelFuelUsed() {
        return levelFuel;
    }

    /** Thrust impulse used over the whole session. */
    public double fuelUsed() {
        return totalFuel;
    }

    public Vec2 cameraCenter() {
        return camera.center();
    }

    public CameraTarget cameraTarget() {
        return camera.target();
    }

    /** The interlude whose region the ship is in, once shown, for the HUD; null when none. */
    public InterludeDef currentInterlude() {
        if (ship == null) {
            return null;
        }
        Vec2 at = ship.centerOfMass();
        for (InterludeDef interlude : level.interludes()) {
            if (shownInterludes.contains(interlude.id()) && interlude.region().contains(at)) {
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
        for (Body body : world.bodies()) {
            if (body.id() == id) {
                return body.userData() instanceof Layer layer ? layer.name().toLowerCase(Locale.ROOT) : "scene";
            }
        }
        return null;
    }
}
