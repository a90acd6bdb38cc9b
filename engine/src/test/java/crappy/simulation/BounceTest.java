package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.geometry.CircleShape;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * A ball dropped h = 1 m from rest onto a static floor edge rises to e²·h, for e = 0.5 and 0.8.
 * Restitution combines as the larger of the two, so the floor gets e = 0 and the ball e.
 *
 * <p>At the default configuration the tolerance is 2% (the figure asked for). The bounce itself is
 * exact for a constant gravity wherever the touch fell inside the iteration: the contact found at
 * gap s with approach speed u_s sends the ball back at √(e²·(u_s² + 2gs) − 2gs), the speed it would
 * have at s after leaving the floor at e times its speed there (ImpactPasses), so the speculative
 * stop above the floor costs nothing.
 *
 * <p>At the coarse settings ({@link CoarseSettings}, 1 and 2 iterations, 1 and 4 sub-steps, both
 * impulse timings) what is left is the integrator's flight. RK4 flies exactly. Semi-implicit
 * Euler's positions run as if the velocity were half a step's gravity late, which costs u·h/2 on
 * the way down and e·u·h/2 on the way up (sub-step h, u = √(2gh) the impact speed): the apex is
 * e²h − e(1 + e)·u·h/2. Slack g·deltaT²: the apex is sampled at update ends (at most g·deltaT²/8
 * low), and semi-implicit Euler's departure from the parabola between the gap and the floor,
 * which the rebound speed's energy balance does not see, is of order g·h·H (measured up to
 * 1.03·g·deltaT² at one sub-step of 1/60 s); 2·g·deltaT² covers both.
 */
class BounceTest {
    private static final double DROP = 1.0;

    /** Highest point of the ball's bottom after the first bounce, in a world at {@code config}; it starts {@code drop} above the floor. */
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

    /** {low, high} of apex − e²h from the class comment. */
    static double[] band(WorldConfig config, double e) {
        if (CoarseSettings.isDefault(config)) {
            double tolerance = 0.02 * e * e * DROP;
            return new double[] {-tolerance, tolerance};
        }
        double g = CoarseSettings.G;
        double u = Math.sqrt(2 * g * DROP);
        double flight = config.integrator() == Integrator.SEMI_IMPLICIT_EULER
                ? -e * (1 + e) * u * config.substepDeltaT() / 2
                : 0.0;
        double slack = config.integrator() == Integrator.SEMI_IMPLICIT_EULER
                ? 2 * g * config.deltaT() * config.deltaT()
                : g * config.deltaT() * config.deltaT();
        return new double[] {flight - slack, flight + slack};
    }

    /** For e = 0.5 and 0.8: the default configuration, then every coarse one. */
    static Stream<Arguments> settings() {
        List<Arguments> out = new ArrayList<>();
        for (double e : new double[] {0.5, 0.8}) {
            out.add(Arguments.of(e, CoarseSettings.named(WorldConfig.DEFAULT)));
            for (ImpulseTiming timing : ImpulseTiming.values()) {
                for (WorldConfig config : CoarseSettings.grid(timing, 1, 2)) {
                    for (int substeps : new int[] {1, 4}) {
                        out.add(Arguments.of(e, CoarseSettings.named(config.withSubsteps(substeps))));
                    }
                }
            }
        }
        return out.stream();
    }

    @ParameterizedTest(name = "e={0} {1}")
    @MethodSource("settings")
    void ballBouncesToESquaredHWithinItsBand(double e, WorldConfig config) {
        double apex = firstApex(config, e, DROP);
        double error = apex - e * e * DROP;
        double[] band = band(config, e);
        System.out.printf("bounce e=%.1f %s: apex %.5f, error %+.5f (%+.2f%%), band [%+.5f, %+.5f]%n", e,
                CoarseSettings.label(config), apex, error, 100 * error / (e * e * DROP), band[0], band[1]);
        assertTrue(error >= band[0] && error <= band[1], CoarseSettings.label(config) + ": apex " + apex
                + " is " + error + " from e²h, outside [" + band[0] + ", " + band[1] + "]");
    }
}
