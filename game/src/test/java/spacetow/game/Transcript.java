package spacetow.game;

import crappy.world.StateHash;
import java.util.ArrayList;
import java.util.List;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;
import spacetow.level.LevelCatalog;

/**
 * Replays an input script from a shipped level and writes down what happened, one line per
 * event (fuel use left out: it is one line per thrusting update), each with the state hash after
 * its update, then {@code end <updates> <hash>}. Comparing whole transcripts pins every event's
 * update number and the state at each of them.
 */
final class Transcript {
    private Transcript() {
    }

    static List<String> of(int levelIndex, InputScript script) {
        GameSession session = new GameSession(LevelCatalog.shipped().levels(), levelIndex, 1L);
        List<String> lines = new ArrayList<>();
        for (InputFrame frame : script.frames()) {
            for (GameEvent event : session.step(frame)) {
                if (!(event instanceof GameEvent.FuelUsed)) {
                    lines.add(event.update() + " " + describe(event) + " " + StateHash.hex(session.stateHash()));
                }
            }
        }
        lines.add("end " + session.updates() + " " + StateHash.hex(session.stateHash()));
        return lines;
    }

    private static String describe(GameEvent event) {
        String detail;
        if (event instanceof GameEvent.Unfrozen e) {
            detail = e.what().name();
        } else if (event instanceof GameEvent.Crash e) {
            detail = e.what() + "/" + e.hit();
        } else if (event instanceof GameEvent.TowBroken e) {
            detail = e.reason().name();
        } else if (event instanceof GameEvent.DebrisSpawned e) {
            detail = e.from() + "/" + e.count();
        } else if (event instanceof GameEvent.InterludeShown e) {
            detail = e.id();
        } else if (event instanceof GameEvent.LevelStarted e) {
            detail = e.levelId();
        } else if (event instanceof GameEvent.LevelComplete e) {
            detail = e.levelId();
        } else {
            detail = "-";
        }
        return event.kind() + " " + detail;
    }
}
