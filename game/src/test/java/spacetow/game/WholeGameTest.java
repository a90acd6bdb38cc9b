package spacetow.game;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;
import spacetow.level.LevelCatalog;

/** The three completing scripts played back to back in one session from level 1 complete the game. */
class WholeGameTest {
    @Test
    void threeCompletingScriptsInARowCompleteTheGame() throws IOException {
        GameSession session = new GameSession(LevelCatalog.shipped().levels(), 0, 1L);
        List<String> milestones = new ArrayList<>();
        for (int level = 1; level <= 3; level++) {
            Path file = Path.of(System.getProperty("spacetow.repo.root", ".."), "fixtures", "inputs",
                    "level" + level + "-complete.txt");
            // Each script was designed from its level's start and idles a few updates after the
            // level is complete; play it up to that update only, so the next script starts the next level.
            for (InputFrame frame : InputScript.read(file).frames()) {
                boolean done = false;
                for (GameEvent e : session.step(frame)) {
                    if (e instanceof GameEvent.LevelComplete c) {
                        milestones.add("complete " + c.levelId());
                        done = true;
                    } else if (e instanceof GameEvent.GameComplete) {
                        milestones.add("game complete");
                    }
                }
                if (done) {
                    break;
                }
            }
        }
        assertEquals(List.of("complete level1", "complete level2", "complete level3", "game complete"), milestones);
        assertEquals(Phase.COMPLETE, session.phase());
        double fuel = session.fuelUsed();
        List<GameEvent> after = session.step(InputFrame.NONE.with(spacetow.input.Control.THRUST));
        assertEquals(List.of(), after, "input is ignored once the game is complete");
        assertEquals(fuel, session.fuelUsed(), 0.0);
    }
}
