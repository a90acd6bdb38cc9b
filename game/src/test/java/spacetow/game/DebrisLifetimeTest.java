package spacetow.game;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import spacetow.input.InputFrame;
import spacetow.level.DebrisDef;
import spacetow.level.LevelDef;

/**
 * A level's debris lifetime ({@link DebrisDef}): each piece leaves at the start of the first update
 * at least its lifetime after the update that spawned it, whatever the bound on pieces, the same
 * in a session resumed while the pieces are still in the world.
 */
class DebrisLifetimeTest {
    /** Strong gravity and a floor 5 below the ship: released, it crashes within 40 updates. */
    private static final LevelDef FALLING = TestLevels.open("[0, -20]", "[0, -95]", "[50, -99]",
            "{ \"start\": [90, -90], \"end\": [90, 90] }", "", "");
    /** Updates between respawns: a key press respawns the ship, the next one releases it. */
    private static final int PERIOD = 60;
    /** Half a second at the test level's 20 ms per update: 25 updates, shorter than a period. */
    private static final double LIFETIME = 0.5;

    private static InputFrame frame(int update) {
        int phase = update % PERIOD;
        return phase == 0 || phase == 2 ? new InputFrame(true, false, false, false, false) : InputFrame.NONE;
    }

    private static GameSession session() {
        return new GameSession(List.of(FALLING.withDebris(new DebrisDef(DebrisDef.LARGEST_MAX_PIECES, LIFETIME))), 0, 1L);
    }

    @Test
    void everyPieceLeavesExactlyItsLifetimeAfterItsWreck() {
        GameSession game = session();
        long lifetime = game.level().debris().lifetimeUpdates(game.level().scene().world().deltaT());
        assertEquals(25, lifetime, "0.5 s at 20 ms per update");
        List<Integer> spawnedAt = new ArrayList<>();
        for (int u = 0; u < 8 * PERIOD; u++) {
            for (GameEvent e : game.step(frame(u))) {
                if (e instanceof GameEvent.DebrisSpawned) {
                    spawnedAt.add(u);
                }
            }
            int last = spawnedAt.isEmpty() ? -1 : spawnedAt.get(spawnedAt.size() - 1);
            // Updates u with last < u < last + lifetime still have it; from last + lifetime on it is gone.
            boolean present = last >= 0 && u < last + lifetime;
            assertEquals(present ? Rules.DEBRIS_PIECES : 0, game.captureSession().debrisIds().size(), "update " + u);
        }
        assertTrue(spawnedAt.size() >= 6, "the ship crashed only " + spawnedAt.size() + " times");
    }

    @Test
    void aSessionResumedWhileDebrisIsAgeingRemovesItAtTheSameUpdate() {
        GameSession original = session();
        List<Long> hashes = new ArrayList<>();
        List<SessionState> states = new ArrayList<>();
        GameSession resumed = null;
        int resumeAfter = -1;
        for (int u = 0; u < 4 * PERIOD; u++) {
            original.step(frame(u));
            hashes.add(original.stateHash());
            states.add(original.captureSession());
            if (resumeAfter < 0 && !original.captureSession().debrisIds().isEmpty()) {
                resumeAfter = u + 10; // partway through the pieces' lifetime
            }
            if (u == resumeAfter) {
                resumed = GameSession.resume(List.of(original.level()), 1L, original.captureSession(),
                        ResumeTest.byIds(original.captureWorld()));
            }
        }
        assertTrue(resumeAfter > 0, "the ship never crashed");
        for (int u = resumeAfter + 1; u < 4 * PERIOD; u++) {
            resumed.step(frame(u));
            assertEquals(hashes.get(u), resumed.stateHash(), "resumed, update " + u);
            assertEquals(states.get(u), resumed.captureSession(), "resumed, update " + u);
        }
    }
}
