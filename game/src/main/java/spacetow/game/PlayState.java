package spacetow.game;

import crappy.dynamics.Body;
import crappy.dynamics.Connector;
import crappy.math.Vec2;
import crappy.world.World;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.TreeMap;
import spacetow.input.InputFrame;
import spacetow.level.LevelDef;

/**
 * The changeable state of one game session, shared by the session's rooms: the play loop
 * ({@link PlayLoop}) and the contact rules ({@link ContactRules}) change it during an update, the
 * snapshot and restore ({@link SessionRestore}) copy it to and from a {@link SessionState}, and
 * {@link GameSession} reads it. Only the levels and the seed are fixed at creation.
 */
final class PlayState {
    final List<LevelDef> levels;
    /** Seeds the debris; recorded with traces. */
    final long seed;
    final EventLog events = new EventLog();

    /** Updates done so far: the number the next update's events carry. */
    int update;
    /** 0-based index of {@link #level} in {@link #levels}. */
    int levelIndex;
    LevelDef level;
    /** The current level's world. */
    World world;
    /** The ship, or null while destroyed. */
    Body ship;
    /** The payload, or null while destroyed. */
    Body payload;
    /**
     * Engine id of every debris piece in the world to the update that spawned it. A TreeMap:
     * ascending ids are creation order, so the oldest pieces come first, the same on every run.
     */
    final TreeMap<Integer, Integer> debrisBorn = new TreeMap<>();
    /** The tow rope, or null when not towing. */
    Connector rope;
    boolean shipFrozen;
    boolean payloadFrozen;
    Phase phase;
    /** Where the crash that ended play happened, kept until the respawn; null when none. */
    Vec2 crashSite;
    /** The update of the win (meaningful in phase WON). */
    int winUpdate;
    /** Thrust impulse used in the current level, N·s. */
    double levelFuel;
    /** Thrust impulse used over the whole session, N·s. */
    double totalFuel;
    /** Ids of the current level's interludes already shown, in the order shown. */
    final Set<String> shownInterludes = new LinkedHashSet<>();
    Camera camera;
    /** The frame of the last update. */
    InputFrame previous = InputFrame.NONE;
    /** Whether the worlds of this session skip stages a scene does not need. */
    boolean stageSkipping = true;

    PlayState(List<LevelDef> levels, long seed) {
        this.levels = List.copyOf(levels);
        this.seed = seed;
    }

    /** Records {@code event} as one of this update's. */
    void emit(GameEvent event) {
        events.add(event);
    }
}
