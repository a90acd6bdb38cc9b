package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import crappy.world.World;
import org.junit.jupiter.api.Test;

/**
 * A stack of ten unit boxes on a floor stands for 60 simulated seconds: the top box drifts less
 * than 1% of its size from where it came to rest after the first half second.
 */
class StackTest {
    static final int BOXES = 10;

    /** Builds the stack; boxes start 1 mm apart so nothing overlaps at the start. */
    static Body[] stack(World world) {
        ContactScenes.floor(world, 10, 0.6, 0.0);
        Body[] boxes = new Body[BOXES];
        for (int i = 0; i < BOXES; i++) {
            boxes[i] = ContactScenes.dynamic(world, PolygonShape.box(0.5, 0.5), 0, 0.5 + i * 1.001, 0.6, 0.0);
        }
        return boxes;
    }

    /** Largest distance of the top box from its rest position over {@code updates} updates. */
    static double topDrift(int updates) {
        World world = new World();
        Body[] boxes = stack(world);
        for (int i = 0; i < 25; i++) {
            world.update();
        }
        Body top = boxes[BOXES - 1];
        Vec2 rest = top.position();
        double worst = 0;
        for (int i = 0; i < updates; i++) {
            world.update();
            worst = Math.max(worst, top.position().minus(rest).length());
        }
        return worst;
    }

    @Test
    void tenBoxStackStandsForSixtySeconds() {
        long t0 = System.nanoTime();
        double drift = topDrift(3000);
        System.out.println("stack drift " + drift + " in " + (System.nanoTime() - t0) / 1e9 + " s");
        assertTrue(drift < 0.01, "top box drifted " + drift);
    }
}
