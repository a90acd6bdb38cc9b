package spacetow.bench.extremes;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/**
 * The same scene translated by 10³, 10⁶ and 10⁹ (docs/stability.md). Up to 10⁶ every body stays
 * within 10⁻⁶ units of the untranslated run over 5 s. At 10⁹ positions are resolved only to
 * ulp(10⁹) ≈ 1.2·10⁻⁷, and each of the 250 · 200 sub-steps rounds every position once, by at most
 * half an ulp: 2.5·10⁴ ulp is the documented precision limit there.
 */
class FarFromOriginExtremesTest {
    private static final int UPDATES = 250;
    private static final int SUBSTEPS_PER_UPDATE = 200;

    @Test
    void sceneBehavesTheSameAThousandAndAMillionUnitsOut() {
        for (double offset : new double[] {1e3, 1e6}) {
            FarFromOrigin.Result r = FarFromOrigin.compare(offset, UPDATES);
            System.out.println("far " + offset + ": " + java.util.Arrays.toString(r.deviations()));
            assertTrue(r.worst() <= 1e-6, () -> "at offset " + offset + " the scene deviates by " + r.worst());
        }
    }

    @Test
    void aBillionUnitsOutTheDeviationStaysWithinOneRoundingPerSubStep() {
        FarFromOrigin.Result r = FarFromOrigin.compare(1e9, UPDATES);
        double limit = 0.5 * UPDATES * SUBSTEPS_PER_UPDATE * r.ulp();
        System.out.println("far 1e9: " + java.util.Arrays.toString(r.deviations()) + ", limit " + limit);
        assertTrue(r.worst() <= limit, () -> "at offset 1e9 the scene deviates by " + r.worst() + " > " + limit);
    }
}
