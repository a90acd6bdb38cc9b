package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.world.WorldConfig;
import org.junit.jupiter.api.Test;

/**
 * A ball dropped h = 1 m onto a floor edge rises to e²·h, at coarse settings, within a band worked
 * out from how the solver meets the floor. H is the iteration, u = √(2gh) the impact speed, τ ∈
 * [0, 1) the part of the next iteration's travel that the gap s = τ·u·H left after the last free
 * iteration is.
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
class ThisIterationBounceTest {
    private static final double DROP = 1.0;

    static double firstApex(WorldConfig config, double e) {
        return BounceTest.firstApex(config, e, DROP);
    }

    /** {low, high} of apex − e²h from the class comment. */
    static double[] band(WorldConfig config, double e) {
        double g = CoarseSettings.G;
        double u = Math.sqrt(2 * g * DROP);
        double iteration = config.iterationDeltaT();
        double a;
        double b;
        if (config.contacts().timing() == ImpulseTiming.THIS_ITERATION) {
            double f = config.constantAccelerationFraction();
            a = f / (1 + f);
            b = 1 - e * e;
        } else {
            a = 0;
            b = 1 - e * e;
        }
        double flight = config.integrator() == Integrator.SEMI_IMPLICIT_EULER
                ? -e * (1 + e) * u * config.substepDeltaT() / 2
                : 0.0;
        double slack = g * config.deltaT() * config.deltaT();
        return new double[] {Math.min(a, b) * u * iteration + flight - slack,
                Math.max(a, b) * u * iteration + flight + slack};
    }

    private static void check(double e) {
        for (ImpulseTiming timing : ImpulseTiming.values()) {
            for (WorldConfig config : CoarseSettings.grid(timing, 1, 2)) {
                for (int substeps : new int[] {1, 4}) {
                    WorldConfig c = config.withSubsteps(substeps);
                    double apex = firstApex(c, e);
                    double error = apex - e * e * DROP;
                    double[] band = band(c, e);
                    System.out.printf("bounce e=%.1f %s: apex %.5f, error %+.5f (%+.2f%%), band [%+.5f, %+.5f]%n", e,
                            CoarseSettings.label(c), apex, error, 100 * error / (e * e * DROP), band[0], band[1]);
                    assertTrue(error >= band[0] && error <= band[1], CoarseSettings.label(c) + ": apex " + apex
                            + " is " + error + " from e²h, outside [" + band[0] + ", " + band[1] + "]");
                }
            }
        }
    }

    @Test
    void ballBouncesToESquaredHWithinTheTimingBandForHalfRestitution() {
        check(0.5);
    }

    @Test
    void ballBouncesToESquaredHWithinTheTimingBandForRestitutionPointEight() {
        check(0.8);
    }
}
