package spacetow.bench.extremes;

import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Integrator;
import org.junit.jupiter.api.Test;

/**
 * Long runs, shortened to 10⁵ updates here (10⁶ in {@code spacetow bench extremes}) at the bench's
 * configuration, 10 iterations of 1 sub-step per 0.02 s (docs/stability.md).
 */
class LongRunExtremesTest {
    private static final long UPDATES = 100_000;

    /**
     * The box settles within the slop (0.0005, plus what 10 iterations leave) in its first updates and
     * then must not move at all: creep and tilt bounded by 10⁻⁵ for the whole run.
     */
    @Test
    void restingBoxDoesNotCreep() {
        LongRuns.RestResult r = LongRuns.rest(LongRuns.fastConfig(Integrator.SEMI_IMPLICIT_EULER), UPDATES);
        System.out.println("rest " + r);
        assertTrue(r.creep() <= 1e-5, () -> "creep " + r.creep());
        assertTrue(r.settle() <= 1e-3, () -> "settle " + r.settle());
        assertTrue(r.tilt() <= 1e-5, () -> "tilt " + r.tilt());
    }

    /** Semi-implicit Euler keeps the spring's energy within the closed-form band of its modified energy. */
    @Test
    void undampedSpringEnergyStaysInTheSymplecticBand() {
        LongRuns.SpringResult r = LongRuns.spring(LongRuns.fastConfig(Integrator.SEMI_IMPLICIT_EULER), UPDATES);
        System.out.println("spring " + r);
        assertTrue(r.minEnergyRatio() >= r.boundLow() - 1e-9, () -> "energy fell to " + r.minEnergyRatio());
        assertTrue(r.maxEnergyRatio() <= r.boundHigh() + 1e-9, () -> "energy rose to " + r.maxEnergyRatio());
    }

    /** RK4 dissipates slightly (its amplification factor is below 1 at h·ω = 0.02) and never gains energy. */
    @Test
    void undampedSpringUnderRk4NeverGainsEnergy() {
        LongRuns.SpringResult r = LongRuns.spring(LongRuns.fastConfig(Integrator.RK4), UPDATES);
        assertTrue(r.maxEnergyRatio() <= 1 + 1e-9, () -> "energy rose to " + r.maxEnergyRatio());
        assertTrue(r.minEnergyRatio() >= 0.99, () -> "energy fell to " + r.minEnergyRatio());
    }
}
