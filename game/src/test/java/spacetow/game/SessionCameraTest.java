package spacetow.game;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;
import spacetow.level.LevelCatalog;

/** The camera through a crash and a respawn (where a careless camera would jump to NaN): finite throughout, targets in order. */
class SessionCameraTest {
    @Test
    void followsShipThenCrashSiteThenShipAgainAndStaysFinite() throws IOException {
        Path file = Path.of(System.getProperty("spacetow.repo.root", ".."), "fixtures", "inputs", "level1-crash.txt");
        GameSession session = new GameSession(LevelCatalog.shipped().levels(), 0, 1L);
        List<CameraTarget> targets = new ArrayList<>();
        for (InputFrame frame : InputScript.read(file).frames()) {
            session.step(frame);
            assertTrue(session.cameraCenter().isFinite(), "update " + session.updates());
            if (targets.isEmpty() || targets.get(targets.size() - 1) != session.cameraTarget()) {
                targets.add(session.cameraTarget());
            }
        }
        assertEquals(List.of(CameraTarget.SHIP, CameraTarget.CRASH_SITE, CameraTarget.SHIP), targets);
        // 50 updates after the respawn the camera has covered 1 - 0.95^50 = 92% of the way back.
        double start = session.level().ship().position().y();
        assertTrue(Math.abs(session.cameraCenter().y() - start) < 0.1 * 6.0, session.cameraCenter().toString());
    }

    @Test
    void afterTheWinTheCameraFollowsThePayload() throws IOException {
        Path file = Path.of(System.getProperty("spacetow.repo.root", ".."), "fixtures", "inputs", "level1-complete.txt");
        GameSession session = new GameSession(LevelCatalog.shipped().levels(), 0, 1L);
        for (InputFrame frame : InputScript.read(file).frames()) {
            session.step(frame);
            if (session.phase() == Phase.WON) {
                assertEquals(CameraTarget.PAYLOAD, session.cameraTarget());
            }
        }
        assertEquals("level2", session.level().id(), "the next level has started");
        assertEquals(CameraTarget.SHIP, session.cameraTarget());
    }
}
