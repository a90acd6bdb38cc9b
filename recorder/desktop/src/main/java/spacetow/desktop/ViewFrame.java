package spacetow.desktop;

import crappy.geometry.Aabb;
import crappy.math.Vec2;
import crappy.world.BodySnapshot;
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

    /**
     * Positions (metres) and rotation terms closer than this draw the same picture: a ten-thousandth
     * of a metre is a hundredth of a pixel even in a 4K-high window showing 10 m.
     */
    static final double UNSEEN = 1e-4;

    /**
     * True when {@code other} draws the same picture: every body in the same pose, the same rope,
     * camera, HUD values and text, to within {@link #UNSEEN}. The update number and body
     * velocities are not compared (the plain picture does not show them), so a game standing still,
     * or a camera creeping the last fraction of a pixel towards its target, is not repainted 50
     * times a second.
     */
    public boolean looksLike(ViewFrame other) {
        return other != null && samePoses(world.bodies(), other.world.bodies())
                && world.connectors().equals(other.world.connectors()) && close(camera.x(), other.camera.x())
                && close(camera.y(), other.camera.y())
                && levelNumber == other.levelNumber && levelTitle.equals(other.levelTitle) && phase == other.phase
                && Double.compare(levelFuel, other.levelFuel) == 0 && Double.compare(totalFuel, other.totalFuel) == 0
                && towInRange == other.towInRange && towing == other.towing && shipFrozen == other.shipFrozen
                && input.equals(other.input) && interlude.equals(other.interlude) && status.equals(other.status);
    }

    private static boolean samePoses(List<BodySnapshot> a, List<BodySnapshot> b) {
        if (a.size() != b.size()) {
            return false;
        }
        for (int i = 0; i < a.size(); i++) {
            BodySnapshot p = a.get(i);
            BodySnapshot q = b.get(i);
            if (p.id() != q.id() || !close(p.x(), q.x()) || !close(p.y(), q.y()) || !close(p.cos(), q.cos())
                    || !close(p.sin(), q.sin()) || p.asleep() != q.asleep()) {
                return false;
            }
        }
        return true;
    }

    private static boolean close(double a, double b) {
        return Math.abs(a - b) < UNSEEN;
    }

    /** This frame with another status line. */
    public ViewFrame withStatus(String line) {
        return new ViewFrame(world, update, levelTitle, levelNumber, background, levelBounds, phase, levelFuel,
                totalFuel, camera, towInRange, towing, shipFrozen, input, interlude, line);
    }
}
