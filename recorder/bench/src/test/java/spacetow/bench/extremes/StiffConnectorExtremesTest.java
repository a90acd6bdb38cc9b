package spacetow.bench.extremes;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.world.WorldConfig;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * Stiff connectors on a 1 g disc (docs/stability.md). Truncated (±10), every stiffness up to 10⁷
 * stays bounded at the default 2 sub-steps, since the force and so the energy it can add are
 * capped. Untruncated, semi-implicit Euler needs h·√(k/m) < 2; with the sub-step count that makes
 * h·ω <= 1 the peak stays within the closed-form bound x₀/√(1 − (hω/2)²) of the discrete orbit, and
 * at the default 2 sub-steps k = 10⁷ blows up in its first update, which the world reports.
 */
class StiffConnectorExtremesTest {
    private static final double MASS = 1e-3;

    @ParameterizedTest(name = "k = {0}")
    @ValueSource(doubles = {1e3, 1e5, 1e6, 1e7})
    void truncatedStiffConnectorStaysBoundedAtTheDefaultSubSteps(double k) {
        StiffConnector.Result r = StiffConnector.run(MASS, k, WorldConfig.DEFAULT_SUBSTEPS, true, 50);
        assertNull(r.failure());
        assertTrue(r.amplitudeRatio() <= 1.01, () -> "peak/initial " + r.amplitudeRatio());
    }

    @ParameterizedTest(name = "k = {0}")
    @ValueSource(doubles = {1e3, 1e5, 1e6, 1e7})
    void untruncatedStiffConnectorFollowsTheDiscreteOrbitWithEnoughSubSteps(double k) {
        int substeps = Math.max(WorldConfig.DEFAULT_SUBSTEPS, StiffConnector.accurateSubsteps(MASS, k,
                WorldConfig.DEFAULT_DELTA_T, WorldConfig.DEFAULT_ITERATIONS));
        StiffConnector.Result r = StiffConnector.run(MASS, k, substeps, false, 50);
        assertNull(r.failure());
        assertTrue(r.hOmega() <= 1.0 + 1e-12, () -> "h·ω " + r.hOmega());
        assertTrue(r.amplitudeRatio() <= r.expectedRatio() * (1 + 1e-6) && r.amplitudeRatio() >= 0.99,
                () -> "peak/initial " + r.amplitudeRatio() + ", closed-form bound " + r.expectedRatio());
    }

    @ParameterizedTest(name = "k = {0}")
    @ValueSource(doubles = {1e6, 1e7})
    void untruncatedStiffConnectorBeyondTheStabilityBoundIsReportedNotRecorded(double k) {
        StiffConnector.Result r = StiffConnector.run(MASS, k, WorldConfig.DEFAULT_SUBSTEPS, false, 50);
        assertTrue(r.hOmega() > 2);
        assertNotNull(r.failure(), () -> "no failure reported: " + r);
        assertEquals("update 1: body 1 field x became NaN (expected a finite value)", r.failure());
    }

    @ParameterizedTest(name = "k = {0}")
    @ValueSource(doubles = {1e6, 1e7})
    void stableSubStepCountIsTheFirstBelowTheBound(double k) {
        int n = StiffConnector.stableSubsteps(MASS, k, WorldConfig.DEFAULT_DELTA_T, WorldConfig.DEFAULT_ITERATIONS);
        double omega = Math.sqrt(k / MASS);
        double h = WorldConfig.DEFAULT_DELTA_T / WorldConfig.DEFAULT_ITERATIONS;
        assertTrue(h / n * omega < 2 && h / (n - 1) * omega >= 2, () -> "stable sub-steps " + n);
        StiffConnector.Result r = StiffConnector.run(MASS, k, n, false, 50);
        assertNull(r.failure());
        assertTrue(r.amplitudeRatio() <= r.expectedRatio() * (1 + 1e-6));
    }
}
