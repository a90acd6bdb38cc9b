package spacetow.game;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;
import spacetow.input.InputFrame;
import spacetow.level.DebrisDef;
import spacetow.level.LevelDef;

/**
 * A level's debris bound ({@link DebrisDef}): beyond it the oldest pieces, lowest ids first, leave
 * as the next update starts, the same on every run and in a session resumed between a crash and
 * the removal it causes.
 */
class DebrisBoundTest {
    /** Strong gravity and a floor 5 below the ship: released, it crashes within 40 updates. */
    private static final LevelDef FALLING = TestLevels.open("[0, -20]", "[0, -95]", "[50, -99]",
            "{ \"start\": [90, -90], \"end\": [90, 90] }", "", "");
    /** Updates between crashes: a key press respawns the ship, the next one releases it, and it crashes before the period ends. */
    private static final int PERIOD = 60;

    private static InputFrame frame(int update) {
        int phase = update % PERIOD;
        return phase == 0 || phase == 2 ? new InputFrame(true, false, false, false, false) : InputFrame.NONE;
    }

    private static GameSession session(int maxPieces) {
        return new GameSession(List.of(FALLING.withDebris(new DebrisDef(maxPieces))), 0, 1L);
    }

    @Test
    void theOldestPiecesBeyondTheBoundLeaveFirstInIdOrder() {
        int bound = 15;
        GameSession game = session(bound);
        TreeSet<Integer> everSpawned = new TreeSet<>();
        int crashes = 0;
        for (int u = 0; u < 10 * PERIOD; u++) {
            List<GameEvent> events = game.step(frame(u));
            int spawned = 0;
            for (GameEvent e : events) {
                if (e instanceof GameEvent.DebrisSpawned d) {
                    spawned += d.count();
                    crashes++;
                }
            }
            List<Integer> present = game.captureSession().debrisIds();
            everSpawned.addAll(present);
            List<Integer> newest = new ArrayList<>(everSpawned).subList(everSpawned.size() - present.size(), everSpawned.size());
            assertEquals(newest, present, "update " + u + ": only the newest pieces stay");
            assertTrue(present.size() <= bound + spawned, "update " + u + ": " + present.size() + " pieces");
        }
        assertTrue(crashes >= 8, "the ship crashed only " + crashes + " times");
        assertEquals(bound, game.captureSession().debrisIds().size());
        assertTrue(everSpawned.size() >= 8 * Rules.DEBRIS_PIECES);
    }

    @Test
    void aBoundOfZeroClearsEachWreckAtTheNextUpdate() {
        GameSession game = session(0);
        for (int u = 0; u < 3 * PERIOD; u++) {
            boolean crashed = game.step(frame(u)).stream().anyMatch(e -> e instanceof GameEvent.DebrisSpawned);
            assertEquals(crashed ? Rules.DEBRIS_PIECES : 0, game.captureSession().debrisIds().size(), "update " + u);
        }
    }

    @Test
    void twoRunsRemoveTheSamePieces() {
        GameSession a = session(9);
        GameSession b = session(9);
        for (int u = 0; u < 6 * PERIOD; u++) {
            a.step(frame(u));
            b.step(frame(u));
            assertEquals(a.stateHash(), b.stateHash(), "update " + u);
            assertEquals(a.captureSession(), b.captureSession(), "update " + u);
        }
    }

    /** Resumed right after a crash that takes the count past the bound, before the update that removes the excess. */
    @Test
    void aSessionResumedBeforeARemovalContinuesExactly() {
        int bound = 9;
        GameSession original = session(bound);
        List<Long> hashes = new ArrayList<>();
        List<SessionState> states = new ArrayList<>();
        int resumeAfter = -1;
        GameSession resumed = null;
        Checkpoint checkpoint = null;
        for (int u = 0; u < 6 * PERIOD; u++) {
            original.step(frame(u));
            hashes.add(original.stateHash());
            states.add(original.captureSession());
            if (resumed == null && original.captureSession().debrisIds().size() > bound) {
                resumeAfter = u;
                resumed = GameSession.resume(List.of(original.level()), 1L, original.captureSession(),
                        ResumeTest.byIds(original.captureWorld()));
                checkpoint = original.capture();
            }
        }
        assertTrue(resumeAfter > 0, "the debris never went past the bound");
        for (int u = resumeAfter + 1; u < 6 * PERIOD; u++) {
            resumed.step(frame(u));
            assertEquals(hashes.get(u), resumed.stateHash(), "resumed, update " + u);
            assertEquals(states.get(u), resumed.captureSession(), "resumed, update " + u);
        }
        assertEquals(bound, states.get(resumeAfter + 1).debrisIds().size(), "the update after the crash removes the excess");
        original.restore(checkpoint);
        for (int u = resumeAfter + 1; u < 6 * PERIOD; u++) {
            original.step(frame(u));
            assertEquals(hashes.get(u), original.stateHash(), "restored, update " + u);
        }
    }
}
