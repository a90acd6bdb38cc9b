package spacetow.game;

import crappy.dynamics.Body;
import crappy.dynamics.Connector;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldState;
import java.util.List;
import spacetow.input.InputFrame;

/**
 * Everything a {@link GameSession} needs to continue from one update exactly as it did the first
 * time: the engine state of the current level's world and the game's own state. Only the session
 * that took it can restore it (it refers to that session's world and bodies, which the engine's
 * restore keeps as the same objects).
 */
public final class Checkpoint {
    final GameSession owner;
    final int levelIndex;
    final World world;
    final WorldState worldState;
    final Body ship;
    final Body payload;
    final Connector rope;
    final boolean shipFrozen;
    final boolean payloadFrozen;
    final Phase phase;
    final Vec2 crashSite;
    final int winUpdate;
    final double levelFuel;
    final double totalFuel;
    final List<String> shownInterludes;
    final Vec2 cameraCenter;
    final CameraTarget cameraTarget;
    final InputFrame previous;
    final int update;
    final int eventCount;

    Checkpoint(GameSession owner, int levelIndex, World world, WorldState worldState, Body ship, Body payload,
            Connector rope, boolean shipFrozen, boolean payloadFrozen, Phase phase, Vec2 crashSite, int winUpdate,
            double levelFuel, double totalFuel, List<String> shownInterludes, Vec2 cameraCenter,
            CameraTarget cameraTarget, InputFrame previous, int update, int eventCount) {
        this.owner = owner;
        this.levelIndex = levelIndex;
        this.world = world;
        this.worldState = worldState;
        this.ship = ship;
        this.payload = payload;
        this.rope = rope;
        this.shipFrozen = shipFrozen;
        this.payloadFrozen = payloadFrozen;
        this.phase = phase;
        this.crashSite = crashSite;
        this.winUpdate = winUpdate;
        this.levelFuel = levelFuel;
        this.totalFuel = totalFuel;
        this.shownInterludes = List.copyOf(shownInterludes);
        this.cameraCenter = cameraCenter;
        this.cameraTarget = cameraTarget;
        this.previous = previous;
        this.update = update;
        this.eventCount = eventCount;
    }

    /** Updates the session had done when this was taken. */
    public int update() {
        return update;
    }
}
