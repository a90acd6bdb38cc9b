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
 * <p>At the default configuration the tolerance is 2% (the figure asked for); the known error
 * sources are far smaller: sampling the apex only at update boundaries (at most g·(0.01 s)²/2 =
 * 0.5 mm), and the bounce starting up to one iteration's travel (≤ 1 mm) above the floor because
 * the speculative contact stops the ball at the surface.
 *
 * <p>At the coarse settings ({@link CoarseSettings}, 1 and 2 iterations, 1 and 4 sub-steps, both
 * impulse timings) the apex lies in a band worked out from how the solver meets the floor. H is
 * the iteration, u = √(2gh) the impact speed, τ ∈ [0, 1) the part of the next iteration's travel
 * that the gap s = τ·u·H left after the last free iteration is.
 *
 * <p>{@link ImpulseTiming#NEXT_ITERATION}: the speculative point stops the ball at the gap s and
 * turns it round at e times its speed there, u² − 2gs, so the apex is e²h + (1 − e²)·s: in
 * [e²h, e²h + (1 − e²)·u·H].
 *
 * <p>{@link ImpulseTiming#THIS_ITERATION} with fraction f: the point may approach at
 * (s/H + f·u)/(1 + f) (plus slop/((1 + f)·H), which shifts the start by under 0.2 mm, inside
 * the slack below), so the passes remove u·(1 − τ)/(1 + f) and move the ball back up by
 * f·H times that; the bounce then starts from there. The apex is e²h + u·H·(f/(1 + f) +
 * τ·(1/(1 + f) − e²)): between min and max of f/(1 + f) and 1 − e², times u·H, above e²h.
 *
 * <p>Semi-implicit Euler's own flight error adds −e(1 + e)·u·h/2 (sub-step h): its positions run
 * as if the velocity were half a step's gravity late, which costs u·h/2 on the way down and
 * e·u·h/2 on the way up. RK4 flies exactly. Slack g·deltaT²: the apex is sampled at update ends
 * (at most g·deltaT²/8 low) and the terms of order g·H² left out above are smaller.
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
        double iteration = config.iterationDeltaT();
        double a = 0;
        double b = 1 - e * e;
        if (config.contacts().timing() == ImpulseTiming.THIS_ITERATION) {
            double f = config.constantAccelerationFraction();
            a = f / (1 + f);
        }
        double flight = config.integrator() == Integrator.SEMI_IMPLICIT_EULER
                ? -e * (1 + e) * u * config.substepDeltaT() / 2
                : 0.0;
        double slack = g * config.deltaT() * config.deltaT();
        return new double[] {Math.min(a, b) * u * iteration + flight - slack,
                Math.max(a, b) * u * iteration + flight + slack};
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
