package spacetow.game;

import crappy.dynamics.ConnectorDef;
import crappy.math.Vec2;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import spacetow.input.InputFrame;
import spacetow.level.InterludeDef;

/**
 * One update of a game session, and the level life cycle (start, respawn). Reads and writes the
 * session's {@link PlayState}; what a touch means during the world's update is the
 * {@link ContactRules}'.
 */
final class PlayLoop {
    private final PlayState s;
    private final ContactRules rules;

    PlayLoop(PlayState state, ContactRules rules) {
        this.s = state;
        this.rules = rules;
    }

    /**
     * One update, in order: {@link #clearOldDebris} → {@link #applyInput} (the single point where input enters: unfreeze,
     * torque, thrust, tow, respawn) → {@code World.update()} (during which the ship's and
     * payload's callbacks apply the contact rules: crashes, hits and the win) →
     * {@link #showInterludes} → {@link #advanceLevel} → {@link #moveCamera}. Returns the events of
     * this update, in the order they happened, stamped with the update's number: the 0-based index
     * of the frame being applied.
     */
    List<GameEvent> step(InputFrame frame) {
        s.events.beginUpdate();
        clearOldDebris();
        applyInput(frame);
        s.world.update();
        showInterludes();
        advanceLevel();
        moveCamera();
        s.previous = frame;
        s.update++;
        return s.events.thisUpdate();
    }

    /**
     * Keeps the level's rules on debris ({@code DebrisDef}): pieces whose lifetime is over, and the
     * oldest pieces beyond the bound, lowest ids first, leave as this update starts. Decided from
     * the session between updates (each piece's spawning update, which a session state captures),
     * so a resumed session removes exactly the same pieces; queued here, the removals apply at the
     * start of {@code World.update()}, so no change is pending between updates, where a checkpoint
     * may be taken. Deterministic because ids ascend in creation order: the oldest piece is the
     * first in {@code debrisBorn}, and the first to expire.
     */
    private void clearOldDebris() {
        long lifetime = s.level.debris().lifetimeUpdates(s.world.config().deltaT());
        int excess = s.debrisBorn.size() - s.level.debris().maxPieces();
        for (Iterator<Map.Entry<Integer, Integer>> pieces = s.debrisBorn.entrySet().iterator(); pieces.hasNext(); ) {
            Map.Entry<Integer, Integer> piece = pieces.next();
            boolean expired = s.update - piece.getValue() >= lifetime;
            if (!expired && excess <= 0) {
                return;
            }
            s.world.removeBody(s.world.body(piece.getKey()));
            pieces.remove();
            excess--;
        }
    }

    /** Input enters here and nowhere else. Reads the frame and the previous one; writes forces, freezing, rope, respawn. */
    private void applyInput(InputFrame frame) {
        if (s.phase == Phase.CRASHED && frame.anyKey() && !s.previous.anyKey()) {
            respawn();
            return;
        }
        if (s.phase != Phase.PLAYING) {
            return;
        }
        if (s.shipFrozen && frame.directional()) {
            s.shipFrozen = false;
            s.ship.setPositionFrozen(false);
            s.ship.setRotationFrozen(false);
            s.emit(new GameEvent.Unfrozen(s.update, Role.SHIP));
        }
        if (!s.shipFrozen) {
            steer(frame);
        }
        if (frame.tow() && s.rope == null) {
            tryAttachRope();
        }
    }

    /** Torque for left/right (left anticlockwise), thrust along the heading; thrust impulse counts as fuel. */
    private void steer(InputFrame frame) {
        double torque = (frame.left() ? Rules.TURN_TORQUE : 0.0) - (frame.right() ? Rules.TURN_TORQUE : 0.0);
        // The optional flight assist: a torque against the spin, -c·I·ω, so that without the keys
        // ω falls by the factor (1 - c·deltaT) each update (exactly so when nothing else turns the ship).
        double damping = s.level.shipAngularDamping();
        if (damping > 0.0) {
            torque -= damping * s.ship.inertia() * s.ship.angularVelocity();
        }
        if (torque != 0.0) {
            s.ship.applyTorque(torque);
        }
        if (frame.thrust()) {
            Vec2 heading = s.ship.transform().rotation().yAxis();
            s.ship.applyForce(heading.x() * Rules.THRUST_FORCE, heading.y() * Rules.THRUST_FORCE);
            // The force acts for the whole update, so its impulse is F·deltaT exactly.
            double impulse = Rules.THRUST_FORCE * s.world.config().deltaT();
            s.levelFuel += impulse;
            s.totalFuel += impulse;
            s.emit(new GameEvent.FuelUsed(s.update, impulse, s.levelFuel));
        }
    }

    /** Attaches the rope when the ship's tow anchor is within range of the payload's centre. */
    private void tryAttachRope() {
        Vec2 anchor = s.ship.transform().apply(Rules.TOW_ANCHOR);
        Vec2 center = s.payload.centerOfMass();
        double distance = anchor.distance(center);
        if (distance > Rules.TOW_RANGE) {
            return;
        }
        s.rope = s.world.addConnector(LevelBodies.rope(s.ship, s.payload, ConnectorDef.IMPLICIT_LENGTH));
        s.emit(new GameEvent.TowAttached(s.update, anchor, center, distance));
        rules.unfreezePayload();
    }

    /** Shows each interlude the first time the ship's centre is inside its region. */
    private void showInterludes() {
        if (s.ship == null || s.phase != Phase.PLAYING) {
            return;
        }
        Vec2 at = s.ship.centerOfMass();
        for (InterludeDef interlude : s.level.interludes()) {
            if (!s.shownInterludes.contains(interlude.id()) && interlude.region().contains(at)) {
                s.shownInterludes.add(interlude.id());
                s.emit(new GameEvent.InterludeShown(s.update, interlude.id()));
            }
        }
    }

    /** After the win, waits {@link Rules#WIN_HOLD_UPDATES}, then completes the level and starts the next. */
    private void advanceLevel() {
        if (s.phase != Phase.WON || s.update - s.winUpdate < Rules.WIN_HOLD_UPDATES) {
            return;
        }
        s.emit(new GameEvent.LevelComplete(s.update, s.level.id(), s.levelFuel));
        if (s.levelIndex + 1 < s.levels.size()) {
            startLevel(s.levelIndex + 1);
        } else {
            s.phase = Phase.COMPLETE;
            s.emit(new GameEvent.GameComplete(s.update));
        }
    }

    /** Follows the ship, the crash site, or the payload after the win; never leaves finite values. */
    private void moveCamera() {
        Vec2 fallback = s.level.ship().position();
        switch (s.phase) {
            case PLAYING -> s.camera.follow(CameraTarget.SHIP, s.ship == null ? null : s.ship.centerOfMass(), fallback);
            case CRASHED -> s.camera.follow(CameraTarget.CRASH_SITE, s.crashSite, fallback);
            default -> s.camera.follow(CameraTarget.PAYLOAD,
                    s.payload == null ? s.crashSite : s.payload.centerOfMass(), fallback);
        }
    }

    /** Level {@code index} (0-based) in a new world, with a frozen ship and payload at their start poses. */
    void startLevel(int index) {
        s.levelIndex = index;
        s.level = s.levels.get(index);
        s.world = LevelBodies.world(s.level);
        s.world.setStageSkipping(s.stageSkipping);
        s.debrisBorn.clear();
        s.rope = null;
        s.phase = Phase.PLAYING;
        s.crashSite = null;
        s.levelFuel = 0.0;
        s.shownInterludes.clear();
        spawnShipAndPayload();
        s.camera = new Camera(s.level.ship().position());
        s.emit(new GameEvent.LevelStarted(s.update, s.level.id()));
    }

    private void spawnShipAndPayload() {
        s.ship = rules.asShip(s.world.addBody(LevelBodies.ship(s.level)));
        s.payload = rules.asPayload(s.world.addBody(LevelBodies.payload(s.level)));
        s.shipFrozen = true;
        s.payloadFrozen = true;
    }

    private void respawn() {
        if (s.ship != null) {
            s.world.removeBody(s.ship);
        }
        if (s.payload != null) {
            s.world.removeBody(s.payload);
        }
        s.rope = null;
        spawnShipAndPayload();
        s.phase = Phase.PLAYING;
        s.crashSite = null;
        s.emit(new GameEvent.Respawn(s.update));
    }
}
