package spacetow.game;

import crappy.math.Vec2;
import java.util.List;
import spacetow.input.InputFrame;

/**
 * A game session's own state between two updates, everything outside the engine that the next
 * updates depend on, as a plain value: bodies and the rope are named by their engine ids, doubles
 * are kept as they are (write them by their bits). Together with the engine's state of the same
 * update and the session's levels and seed, it lets a session in another process continue exactly
 * as the original did ({@link GameSession#resume}).
 *
 * <p>The debris generator has no state to keep: each crash seeds a fresh one from the session
 * seed, the update and the role that crashed. A pending respawn is {@code phase} CRASHED together
 * with {@code previousInput} (a respawn needs a key pressed that was not held the update before).
 *
 * @param update updates done so far (the number the next update's events will carry)
 * @param levelIndex 0-based index of the current level in the session's level list
 * @param shipId engine id of the ship, {@link #NONE} while it is destroyed
 * @param payloadId engine id of the payload, {@link #NONE} while it is destroyed
 * @param debrisIds engine ids of every debris piece in the world, ascending
 * @param debrisBorn for each of {@code debrisIds}, the update that spawned it (its lifetime counts from there)
 * @param ropeId engine id of the tow rope's connector, {@link #NONE} when not towing
 * @param ropeLength the rope's natural length, m, measured when it was attached (the engine's own
 *     state holds only its current length); NaN when not towing
 * @param crashSite where the crash that ended play happened, kept until the respawn; null when none
 * @param winUpdate the update of the win (meaningful in phase WON)
 * @param levelFuel thrust impulse used in the current level, N·s
 * @param totalFuel thrust impulse used over the whole session, N·s
 * @param shownInterludes ids of the current level's interludes already shown, in the order shown
 * @param previousInput the frame of the last update
 */
public record SessionState(int update, int levelIndex, Phase phase, int shipId, int payloadId, List<Integer> debrisIds,
        List<Integer> debrisBorn, int ropeId, double ropeLength, boolean shipFrozen, boolean payloadFrozen, Vec2 crashSite, int winUpdate, double levelFuel,
        double totalFuel, List<String> shownInterludes, Vec2 cameraCenter, CameraTarget cameraTarget,
        InputFrame previousInput) {
    /** The id of a body or connector that does not exist. */
    public static final int NONE = -1;

    public SessionState {
        if (update < 0) {
            throw new IllegalArgumentException("update must be >= 0 but was " + update);
        }
        if (levelIndex < 0) {
            throw new IllegalArgumentException("levelIndex must be >= 0 but was " + levelIndex);
        }
        requireId("shipId", shipId);
        requireId("payloadId", payloadId);
        requireId("ropeId", ropeId);
        for (int id : debrisIds) {
            requireId("debrisIds", id);
        }
        if (debrisBorn.size() != debrisIds.size()) {
            throw new IllegalArgumentException("debrisBorn must give one update for each of the " + debrisIds.size()
                    + " debrisIds but gives " + debrisBorn.size());
        }
        for (int born : debrisBorn) {
            if (born < 0 || born > update) {
                throw new IllegalArgumentException("debrisBorn must hold updates from 0 to " + update + " but holds " + born);
            }
        }
        if (phase == null || cameraTarget == null || cameraCenter == null || previousInput == null) {
            throw new IllegalArgumentException("phase, cameraCenter, cameraTarget and previousInput must not be null");
        }
        debrisIds = List.copyOf(debrisIds);
        debrisBorn = List.copyOf(debrisBorn);
        shownInterludes = List.copyOf(shownInterludes);
    }

    private static void requireId(String field, int id) {
        if (id < NONE) {
            throw new IllegalArgumentException(field + " must be an id >= 0 or " + NONE + " (none) but was " + id);
        }
    }
}
