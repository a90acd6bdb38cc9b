package spacetow.bench.extremes;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Mass ratios (docs/stability.md). A stack holds when neither box sinks or slides more than 1% of
 * its side (0.01), twenty times the solver's slop; the impact matches the closed form to rounding
 * (the solver is one exact impulse exchange, so 1e-12 of the incoming speed is generous).
 */
class MassRatioExtremesTest {

    @ParameterizedTest(name = "1:{0} at {1} iterations")
    @CsvSource({"1e3, 100", "1e4, 400"})
    void heavyBoxRestsOnALightOne(double ratio, int iterations) {
        MassRatio.StackResult r = MassRatio.stack(ratio, iterations, 250);
        System.out.println("stack " + r);
        assertTrue(r.topOverlap() <= 0.01, () -> "top box sank " + r.topOverlap());
        assertTrue(r.bottomOverlap() <= 0.01, () -> "bottom box sank " + r.bottomOverlap());
        assertTrue(r.slide() <= 0.01, () -> "boxes slid " + r.slide());
    }

    @ParameterizedTest(name = "1:{0}, e = {1}")
    @CsvSource({"1e3, 0", "1e3, 1", "1e4, 0", "1e4, 1", "1e6, 0", "1e6, 1"})
    void lightBallBouncesOffAHeavyOneAsTheClosedFormSays(double ratio, double restitution) {
        MassRatio.ImpactResult r = MassRatio.impact(ratio, restitution);
        System.out.println("impact " + r);
        assertTrue(r.velocityError() <= 1e-12, () -> "velocity error " + r.velocityError());
        assertTrue(r.heavyRelativeError() <= 1e-9, () -> "heavy ball relative error " + r.heavyRelativeError());
        assertTrue(r.relativeMomentumError() <= 1e-12, () -> "momentum error " + r.relativeMomentumError());
    }
}
