package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.geometry.Aabb;
import crappy.math.Vec2;
import crappy.world.WorldSnapshot;
import java.util.List;
import org.junit.jupiter.api.Test;
import spacetow.game.Phase;
import spacetow.input.InputFrame;
import spacetow.level.BackgroundDef;

class HudTest {
    private static ViewFrame frame(Phase phase, boolean frozen, boolean inRange) {
        return new ViewFrame(new WorldSnapshot(0, 0.0, 0L, List.of(), List.of(), List.of()), 10, "Level 1: The Pit", 1,
                BackgroundDef.DEFAULT, new Aabb(-5, -10, 5, 5), phase, 12.34, 56.78, Vec2.ZERO, inRange, false, frozen,
                InputFrame.NONE, List.of(), "");
    }

    @Test
    void eachPhaseHasItsMessage() {
        assertEquals(List.of("Arrow keys or W A D to fly"), Hud.message(frame(Phase.PLAYING, true, false)));
        assertEquals(List.of(), Hud.message(frame(Phase.PLAYING, false, false)));
        assertEquals(List.of("Tow in range: press Space"), Hud.message(frame(Phase.PLAYING, false, true)));
        assertEquals(List.of("Crashed!", "Press any key to try again"), Hud.message(frame(Phase.CRASHED, false, false)));
        assertEquals(List.of("Level complete!", "Fuel used 12.3 N\u00b7s"), Hud.message(frame(Phase.WON, false, false)));
        List<String> complete = Hud.message(frame(Phase.COMPLETE, false, false));
        assertEquals("Game complete!", complete.get(0));
        assertTrue(complete.get(1).contains("56.8"), complete.toString());
    }

    @Test
    void withoutPromptsNothingAsksForAKey() {
        assertEquals(List.of(), Hud.message(frame(Phase.PLAYING, true, false), false));
        assertEquals(List.of(), Hud.message(frame(Phase.PLAYING, false, true), false));
        assertEquals(List.of("Crashed!"), Hud.message(frame(Phase.CRASHED, false, false), false));
        assertEquals("Level complete!", Hud.message(frame(Phase.WON, false, false), false).get(0));
    }
}
