package crappy.simulation.extremes;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.bench.extremes.FastBodies;
import crappy.bench.extremes.FastBodies.Bullet;
import crappy.bench.extremes.FastBodies.Wall;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Small bodies at 10³ and 10⁴ units/s against zero-thickness edges and lines (docs/stability.md):
 * no shot may end up on the far side. Circles hold at the default 100 iterations at both speeds;
 * a polygon needs its travel per iteration to stay within about 10 times its size, so the 10⁴ case
 * runs at 1000 iterations (the documented setting).
 */
class SpeedExtremesTest {

    @ParameterizedTest(name = "{0} at {2} units/s vs {1}, {3} iterations")
    @CsvSource({"CIRCLE, EDGE, 1e3, 100", "CIRCLE, LINE, 1e3, 100", "CIRCLE, EDGE, 1e4, 100", "CIRCLE, LINE, 1e4, 100",
        "BOX, EDGE, 1e3, 100", "BOX, LINE, 1e3, 100", "BOX, EDGE, 1e4, 1000", "BOX, LINE, 1e4, 1000"})
    void smallFastBodyNeverPassesAThinWall(Bullet bullet, Wall wall, double speed, int iterations) {
        FastBodies.Result r = FastBodies.fire(bullet, wall, speed, iterations, 40, 11);
        assertEquals(0, r.tunnelled(), () -> r.tunnelled() + " of " + r.shots() + " shots passed: " + r);
    }
}
