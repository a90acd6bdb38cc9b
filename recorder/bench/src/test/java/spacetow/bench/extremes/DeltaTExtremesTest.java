package spacetow.bench.extremes;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * deltaT from 10⁻⁶ to 0.1 s at the default 100 iterations of 2 sub-steps (docs/stability.md). Free
 * fall must land h/t low, as semi-implicit Euler's closed form says (within 1%, which covers the
 * rounding of ~10⁵ additions of a tiny step to y = 100 at deltaT = 10⁻⁶); the resting box must sink
 * no more than its slop plus 20% and not move; the spring's energy must stay in its band.
 */
class DeltaTExtremesTest {

    @ParameterizedTest(name = "deltaT = {0}")
    @ValueSource(doubles = {1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 2e-2, 5e-2, 1e-1})
    void closedFormAnswersHoldAcrossTheDeltaTRange(double deltaT) {
        DeltaTRange.Result r = DeltaTRange.run(deltaT, 200);
        System.out.println("deltaT " + r);
        assertTrue(Math.abs(r.fallRelativeError() - r.fallExpectedRelativeError()) <= 0.01 * r.fallExpectedRelativeError(),
                () -> "free fall relative error " + r.fallRelativeError() + ", expected " + r.fallExpectedRelativeError());
        assertTrue(r.boxSink() <= 0.0006, () -> "box sank " + r.boxSink());
        assertTrue(r.boxVerticalSpeed() <= 1e-6, () -> "box moves at " + r.boxVerticalSpeed());
        assertTrue(r.springEnergyDeviation() <= r.springBound() + 1e-9,
                () -> "spring energy off by " + r.springEnergyDeviation() + " > " + r.springBound());
    }
}
