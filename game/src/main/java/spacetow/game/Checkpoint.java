package spacetow.game;

import crappy.world.World;
import crappy.world.WorldState;

/**
 * Everything a {@link GameSession} needs to continue from one update exactly as it did the first
 * time, within one process: the current level's world with its engine state, the game's own state
 * ({@link SessionState}) and how many events had happened. Only the session that took it can
 * restore it (it refers to that session's world and bodies, which the engine's restore keeps as
 * the same objects); to continue in another process, store {@link #world()} and {@link #session()}
 * and use {@link GameSession#resume}.
 */
public final class Checkpoint {
    final GameSession owner;
    final World world;
    final WorldState worldState;
    final SessionState session;
    final int eventCount;

    Checkpoint(GameSession owner, World world, WorldState worldState, SessionState session, int eventCount) {
        this.owner = owner;
        this.world = world;
        this.worldState = worldState;
        this.session = session;
        this.eventCount = eventCount;
    }

    /** Updates the session had done when this was taken. */
    public int update() {
        return session.update();
    }

    /** The engine state of the current level's world. */
    public WorldState world() {
        return worldState;
    }

    /** The game's own state. */
    public SessionState session() {
        return session;
    }
}
