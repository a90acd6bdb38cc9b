package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.dynamics.Body;
import crappy.geometry.CircleShape;
import crappy.world.World;
import crappy.world.WorldConfig;
import org.junit.jupiter.api.Test;

/**
 * A ball dropped from rest onto a static floor edge rises to e²·h. Restitution combines as the
 * larger of the two, so the floor gets e = 0 and the ball e. Tolerance 2% (the figure);
 * the known error sources are far smaller: sampling the apex only at update boundaries (at most
 * g·(0.01 s)²/2 = 0.5 mm), and the bounce starting up to one iteration's travel (≤ 1 mm) above the
 * floor because the speculative contact stops the ball at the surface.
 */
class BounceTest {
    /** Highest point of the ball's bottom after the first bounce; it starts {@code drop} above the floor. */
    static double firstApex(double e, double drop) {
        return firstApex(WorldConfig.DEFAULT, e, drop);
    }

    /** {@link #firstApex(double, double)} in a world at {@code config}. */
    static double firstApex(WorldConfig config, double e, double drop) {
        World world = new World(config);
        ContactScenes.floor(world, 5, 0.0, 0.0);
        double r = 0.1;
        Body ball = ContactScenes.dynamic(world, CircleShape.of(r), 0, drop + r, 0.0, e);
        boolean bounced = false;
        double apex = 0;
        for (int u = 0; u < 400; u++) {
            world.update();
            double y = ball.position().y() - r;
            double vy = ball.velocity().y();
            bounced |= vy > 0;
            if (bounced) {
                apex = Math.max(apex, y);
                if (vy < 0) {
                    break;
                }
            }
        }
        return apex;
    }

    @Test
    void ballBouncesToESquaredHForHalfRestitution() {
        assertEquals(0.25, firstApex(0.5, 1.0), 0.02 * 0.25);
    }

    @Test
    void ballBouncesToESquaredHForRestitutionPointEight() {
        assertEquals(0.64, firstApex(0.8, 1.0), 0.02 * 0.64);
    }
}
