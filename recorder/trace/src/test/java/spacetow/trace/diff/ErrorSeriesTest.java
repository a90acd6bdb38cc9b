package spacetow.trace.diff;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * The diff's error curve is bounded: under its cap every update is kept as it was; past it the
 * buckets merge in pairs, keeping each run's worst error at its update and the first divergence.
 */
class ErrorSeriesTest {
    private static final FieldGroup POSITION = FieldGroup.POSITION;

    /** A deterministic error for update k: small, varied, 0 before update 100. */
    private static double error(long k) {
        return k < 100 ? 0.0 : 1e-12 * (1 + (k * 2654435761L % 1000));
    }

    private static ErrorSeries fed(int cap, long updates, long spikeAt, double spike) {
        ErrorSeries series = new ErrorSeries(cap);
        for (long k = 0; k <= updates; k++) {
            series.max(POSITION.ordinal(), k, k == spikeAt ? spike : error(k));
            series.max(FieldGroup.VELOCITY.ordinal(), k, 0.0);
        }
        return series;
    }

    private static List<long[]> points(ErrorCurve curve, FieldGroup group) {
        List<long[]> points = new ArrayList<>();
        curve.forEachPoint(group, (update, e) -> points.add(new long[] {update, Double.doubleToRawLongBits(e)}));
        return points;
    }

    @Test
    void underTheCapEveryUpdateIsKeptAsItWas() {
        long updates = ErrorSeries.CAP - 1;
        ErrorCurve curve = fed(ErrorSeries.CAP, updates, -1, 0).upTo(updates);
        assertEquals(1, curve.width());
        List<long[]> points = points(curve, POSITION);
        List<long[]> nonzero = points.stream().filter(p -> p[1] != 0).toList();
        assertEquals(updates - 99, nonzero.size(), "a point for every update with an error");
        for (long[] point : nonzero) {
            assertEquals(Double.doubleToRawLongBits(error(point[0])), point[1], "update " + point[0]);
        }
        for (DiffReport.Bucket b : curve.growth(10)) {
            double max = 0.0;
            for (long k = b.from(); k <= b.to(); k++) {
                max = Math.max(max, error(k));
            }
            assertEquals(max, b.maxErrors()[POSITION.ordinal()], b.from() + ".." + b.to());
        }
    }

    @Test
    void pastTheCapTheWorstPointAndTheFirstDivergenceAreKept() {
        int cap = 64;
        long updates = 1_000_000;
        ErrorCurve curve = fed(cap, updates, 777_777, 5.0).upTo(updates);
        assertTrue(curve.width() > 1, "merged");
        List<long[]> points = points(curve, POSITION);
        assertTrue(points.size() <= cap + 1, points.size() + " points");
        assertEquals(100, points.get(0)[0], "the first divergence is the first point");
        assertEquals(Double.doubleToRawLongBits(error(100)), points.get(0)[1]);
        assertTrue(points.stream().anyMatch(p -> p[0] == 777_777 && p[1] == Double.doubleToRawLongBits(5.0)),
                "the worst point at its update");
        for (int i = 1; i < points.size(); i++) {
            assertTrue(points.get(i)[0] > points.get(i - 1)[0], "in update order");
        }
        double worst = 0.0;
        for (DiffReport.Bucket b : curve.growth(10)) {
            worst = Math.max(worst, b.maxErrors()[POSITION.ordinal()]);
            if (b.from() <= 777_777 && 777_777 <= b.to()) {
                assertEquals(5.0, b.maxErrors()[POSITION.ordinal()]);
            }
        }
        assertEquals(5.0, worst);
        assertEquals(0, points(curve, FieldGroup.VELOCITY).stream().filter(p -> p[1] != 0).count());
    }

    @Test
    void theCurveDependsOnTheUpdatesAloneAndANaNStays() {
        ErrorCurve a = fed(16, 10_000, 5_000, Double.NaN).upTo(10_000);
        ErrorCurve b = fed(16, 10_000, 5_000, Double.NaN).upTo(10_000);
        assertEquals(a, b);
        boolean nan = false;
        for (DiffReport.Bucket bucket : a.growth(4)) {
            nan |= Double.isNaN(bucket.maxErrors()[POSITION.ordinal()]);
        }
        assertTrue(nan, "a NaN error is not merged away");
    }
}
