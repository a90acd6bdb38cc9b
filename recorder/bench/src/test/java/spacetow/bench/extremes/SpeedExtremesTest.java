package spacetow.bench.extremes;

import spacetow.bench.extremes.FastBodies.Bullet;
import spacetow.bench.extremes.FastBodies.Wall;
import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Small bodies at 10³ and 10⁴ units/s against zero-thickness edges and lines (docs/stability.md):
 * no shot may cross the wall between its ends. At the default 100 iterations the bodies travel 10
 * and 100 times their size per iteration; at 10 iterations, 1000 times. A polygon reaching a wall
 * from beyond its end within one iteration is the case that needed the end-point contact.
 */
class SpeedExtremesTest {

    @ParameterizedTest(name = "{0} at {2} units/s vs {1}, {3} iterations")
    @CsvSource({"CIRCLE, EDGE, 1e3, 100", "CIRCLE, LINE, 1e3, 100", "CIRCLE, EDGE, 1e4, 100", "CIRCLE, LINE, 1e4, 100",
        "BOX, EDGE, 1e3, 100", "BOX, LINE, 1e3, 100", "BOX, EDGE, 1e4, 100", "BOX, LINE, 1e4, 100",
        "CIRCLE, LINE, 1e4, 10", "BOX, EDGE, 1e4, 10", "BOX, LINE, 1e4, 10"})
    void smallFastBodyNeverPassesAThinWall(Bullet bullet, Wall wall, double speed, int iterations) {
        FastBodies.Result r = FastBodies.fire(bullet, wall, speed, iterations, 60, 7);
        assertEquals(0, r.tunnelled(), () -> r.tunnelled() + " of " + r.shots() + " shots passed: " + r);
    }
}
