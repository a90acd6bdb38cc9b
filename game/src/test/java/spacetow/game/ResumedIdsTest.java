package spacetow.game;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.DynamicsState;
import crappy.world.BodySnapshot;
import crappy.world.ConnectorSnapshot;
import crappy.world.WorldSnapshot;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;
import spacetow.level.LevelCatalog;
import spacetow.level.LevelDef;

/**
 * A resumed session gives out exactly the body and connector ids the uninterrupted one does: resumed
 * after each crash (the wrecked ship or payload has left the world, so its id is a gap below the
 * next id) and after each respawn, it has the same ids in its world after every update to the end
 * of the script, and the same next ids wherever the state can be captured.
 */
class ResumedIdsTest {
    private static final long SEED = 1L;
    private static final List<LevelDef> LEVELS = LevelCatalog.shipped().levels();

    @ParameterizedTest(name = "{0}")
    @ValueSource(strings = {"level1-lose", "level2-lose", "level3-lose", "level2-crash"})
    void aResumedSessionGivesOutTheIdsTheOriginalDoes(String script) throws IOException {
        Path file = Path.of(System.getProperty("spacetow.repo.root", ".."), "fixtures", "inputs", script + ".txt");
        List<InputFrame> frames = InputScript.read(file).frames();
        GameSession original = new GameSession(LEVELS, Integer.parseInt(script.substring(5, 6)) - 1, SEED);
        List<String> ids = new ArrayList<>();
        List<GameSession> resumed = new ArrayList<>();
        List<Integer> resumedAt = new ArrayList<>();
        boolean gapSeen = false;
        for (InputFrame frame : frames) {
            List<GameEvent> events = original.step(frame);
            ids.add(ids(original));
            if (events.stream().anyMatch(e -> e instanceof GameEvent.Crash || e instanceof GameEvent.Respawn)) {
                gapSeen |= hasGap(original);
                resumed.add(GameSession.resume(LEVELS, SEED, original.captureSession(),
                        ResumeTest.byIds(original.captureWorld())));
                resumedAt.add(original.updates());
            }
        }
        assertTrue(gapSeen, script + " never left an id gap below the next id, so resuming it proves nothing");
        for (int i = 0; i < resumed.size(); i++) {
            GameSession session = resumed.get(i);
            assertEquals(ids.get(resumedAt.get(i) - 1), ids(session), script + " just resumed after update " + resumedAt.get(i));
            for (int u = resumedAt.get(i) + 1; u <= frames.size(); u++) {
                session.step(frames.get(u - 1));
                assertEquals(ids.get(u - 1), ids(session), script + " resumed after update " + resumedAt.get(i) + ", update " + u);
            }
        }
    }

    /** The ids of every body and connector in the session's world, and the next ids when the state can be captured. */
    private static String ids(GameSession session) {
        WorldSnapshot snapshot = session.snapshot();
        StringBuilder sb = new StringBuilder("bodies");
        for (BodySnapshot b : snapshot.bodies()) {
            sb.append(' ').append(b.id());
        }
        sb.append(", connectors");
        for (ConnectorSnapshot c : snapshot.connectors()) {
            sb.append(' ').append(c.id());
        }
        try {
            DynamicsState dynamics = session.captureWorld().dynamics();
            sb.append(", next body ").append(dynamics.nextBodyId()).append(", next connector ").append(dynamics.nextConnectorId());
        } catch (IllegalStateException queuedChanges) {
            sb.append(", bodies queued");
        }
        return sb.toString();
    }

    /** True when an id below the next body id belongs to no body in the world (a body that has left). */
    private static boolean hasGap(GameSession session) {
        int next = session.captureWorld().dynamics().nextBodyId();
        return session.snapshot().bodies().size() < next;
    }
}
