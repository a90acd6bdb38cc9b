package spacetow.desktop;

import crappy.geometry.Aabb;
import crappy.math.Vec2;
import crappy.world.WorldSnapshot;
import java.util.List;
import spacetow.game.Phase;
import spacetow.input.InputFrame;
import spacetow.level.BackgroundDef;

/**
 * Everything the window draws for one update, copied out of the game session by the simulation
 * thread at the end of the update and published whole. It is immutable, so painting on the event
 * thread reads a consistent picture without locks and without waiting on the simulation (painting
 * through locks shared with the update loop would flicker).
 *
 * @param world the engine's snapshot after the update
 * @param update updates done so far in the session (or the trace's update number in the viewer)
 * @param levelTitle the level's title as its file names it
 * @param levelNumber 1-based position of the level in play order
 * @param levelBounds world bounds of the level's static bodies, for the background and fit views
 * @param camera the view's centre, already smoothed and finite
 * @param towInRange the rope could be attached now (ship anchor within range of the payload)
 * @param input the keys that drove this update (the thrust flame is drawn from it)
 * @param interlude lines of the interlude text the ship is flying through; empty when none
 * @param status a line about the run itself (recording, viewer position); empty when none
 */
public record ViewFrame(WorldSnapshot world, long update, String levelTitle, int levelNumber, BackgroundDef background,
        Aabb levelBounds, Phase phase, double levelFuel, double totalFuel, Vec2 camera, boolean towInRange,
        boolean towing, boolean shipFrozen, InputFrame input, List<String> interlude, String status) {
    public ViewFrame {
        interlude = List.copyOf(interlude);
    }

    /** This frame with another status line. */
    public ViewFrame withStatus(String line) {
        return new ViewFrame(world, update, levelTitle, levelNumber, background, levelBounds, phase, levelFuel,
                totalFuel, camera, towInRange, towing, shipFrozen, input, interlude, line);
    }
}
