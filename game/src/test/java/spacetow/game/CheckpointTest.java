package spacetow.game;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;
import spacetow.level.LevelCatalog;

/** Seeking back to a checkpoint and replaying from there gives the same states and events as the first time. */
class CheckpointTest {
    @ParameterizedTest(name = "{0} from update {1}")
    @CsvSource({"level1-lose, 800", "level1-lose, 1070", "level3-complete, 6230", "level1-crash, 300", "level1-complete, 1800"})
    void replayFromACheckpointMatchesTheFirstRun(String script, int at) throws IOException {
        Path file = Path.of(System.getProperty("spacetow.repo.root", ".."), "fixtures", "inputs", script + ".txt");
        List<InputFrame> frames = InputScript.read(file).frames();
        int level = Integer.parseInt(script.substring(5, 6)) - 1;
        GameSession session = new GameSession(LevelCatalog.shipped().levels(), level, 1L);
        for (int i = 0; i < at; i++) {
            session.step(frames.get(i));
        }
        Checkpoint checkpoint = session.capture();
        List<Long> first = runRest(session, frames, at);
        List<GameEvent> firstEvents = session.events();
        session.restore(checkpoint);
        assertEquals(at, session.updates());
        List<Long> second = runRest(session, frames, at);
        assertEquals(first, second);
        assertEquals(firstEvents, session.events());
    }

    private static List<Long> runRest(GameSession session, List<InputFrame> frames, int from) {
        List<Long> hashes = new ArrayList<>();
        for (int i = from; i < frames.size(); i++) {
            session.step(frames.get(i));
            hashes.add(session.stateHash());
            hashes.add(Double.doubleToRawLongBits(session.cameraCenter().x()));
        }
        return hashes;
    }

    @Test
    void aCheckpointBelongsToItsSession() {
        GameSession a = new GameSession(LevelCatalog.shipped().levels(), 0, 1L);
        GameSession b = new GameSession(LevelCatalog.shipped().levels(), 0, 1L);
        a.step(InputFrame.NONE);
        Checkpoint checkpoint = a.capture();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> b.restore(checkpoint));
        assertTrue(e.getMessage().contains("another game session"), e.getMessage());
    }
}
