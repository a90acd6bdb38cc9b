package spacetow.trace.diff;

import java.util.Arrays;

/**
 * The largest error of each field group per run of updates, grown as a diff walks the updates
 * (the length of the runs is known only at their end): what the growth curve and the plot are
 * drawn from, in a memory that does not grow with the run.
 *
 * <p>It keeps at most {@link #CAP} buckets per group, each the largest error over a run of
 * {@code width} updates and the update where it was met (the first, on ties). The width starts at
 * 1, so a diff of fewer than {@value #CAP} updates keeps every update's error; when an update falls
 * past the last bucket, neighbouring buckets are merged in pairs and the width doubles. Which
 * buckets merge depends on the update numbers alone, so the curve is deterministic; merging keeps
 * the larger error with its update, so the worst point of every run is never lost. The first
 * update with an error is kept apart with its error, so the first divergence is never merged away
 * either. 4 groups × {@value #CAP} buckets × 16 bytes: 256 KiB at most.
 */
final class ErrorSeries {
    /** Buckets per group at most: a diff of fewer updates keeps every update. */
    static final int CAP = 4096;

    private final int cap;
    private double[][] errors = new double[FieldGroup.values().length][0];
    private long[][] at = new long[FieldGroup.values().length][0];
    private final long[] firstUpdate = new long[FieldGroup.values().length];
    private final double[] firstError = new double[FieldGroup.values().length];
    private long width = 1;

    ErrorSeries() {
        this(CAP);
    }

    /** A series of at most {@code cap} buckets per group (even, so that buckets merge in pairs). */
    ErrorSeries(int cap) {
        this.cap = cap;
        Arrays.fill(firstUpdate, -1);
    }

    /** Raises the error of group {@code group} at update {@code update} to {@code error} when larger. */
    void max(int group, long update, double error) {
        while (update / width >= cap) {
            mergePairs();
        }
        int bucket = (int) (update / width);
        if (bucket >= errors[group].length) {
            int size = (int) Math.min(cap, Math.max(bucket + 1L, 2L * errors[group].length));
            for (int g = 0; g < errors.length; g++) {
                errors[g] = Arrays.copyOf(errors[g], size);
                at[g] = Arrays.copyOf(at[g], size);
            }
        }
        // Math.max, as the largest error is taken everywhere: a NaN stays once met.
        double raised = Math.max(errors[group][bucket], error);
        if (!sameBits(raised, errors[group][bucket])) {
            errors[group][bucket] = raised;
            at[group][bucket] = update;
        }
        if (firstUpdate[group] < 0 && error > 0.0) {
            firstUpdate[group] = update;
            firstError[group] = error;
        }
    }

    /** Halves the buckets: bucket i becomes the larger of 2i and 2i + 1 (the earlier on ties, a NaN over any number). */
    private void mergePairs() {
        for (int g = 0; g < errors.length; g++) {
            double[] e = errors[g];
            long[] u = at[g];
            int merged = (e.length + 1) / 2;
            for (int i = 0; i < merged; i++) {
                int left = 2 * i;
                int right = left + 1;
                double larger = right < e.length ? Math.max(e[left], e[right]) : e[left];
                u[i] = sameBits(larger, e[left]) ? u[left] : u[right];
                e[i] = larger;
            }
            Arrays.fill(e, merged, e.length, 0.0);
            Arrays.fill(u, merged, u.length, 0L);
        }
        width *= 2;
    }

    private static boolean sameBits(double a, double b) {
        return Double.doubleToRawLongBits(a) == Double.doubleToRawLongBits(b);
    }

    /** The curve over updates 0 to {@code last}: the buckets within them, their errors and updates. */
    ErrorCurve upTo(long last) {
        double[][] e = new double[errors.length][];
        long[][] u = new long[errors.length][];
        long buckets = Math.max(0, last) / width + 1;
        for (int g = 0; g < errors.length; g++) {
            int n = (int) Math.min(buckets, errors[g].length);
            int kept = 0;
            e[g] = new double[n];
            u[g] = new long[n];
            for (int i = 0; i < n; i++) {
                if (at[g][i] <= last) {
                    e[g][kept] = errors[g][i];
                    u[g][kept] = at[g][i];
                    kept++;
                }
            }
            e[g] = Arrays.copyOf(e[g], kept);
            u[g] = Arrays.copyOf(u[g], kept);
        }
        long[] first = firstUpdate.clone();
        double[] firstErrors = firstError.clone();
        for (int g = 0; g < first.length; g++) {
            if (first[g] > last) {
                first[g] = -1;
            }
        }
        return new ErrorCurve(Math.max(0, last), width, u, e, first, firstErrors);
    }
}
