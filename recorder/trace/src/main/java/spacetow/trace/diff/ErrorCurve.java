package spacetow.trace.diff;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * The error growth of a diff: for each field group, points (an update and the largest absolute
 * error of the group met over the bodies present in both traces) in update order, as
 * {@link ErrorSeries} kept them. A diff of fewer than {@value ErrorSeries#CAP} updates has a point
 * for every update ({@link #width()} 1); a longer one has one point per run of {@code width}
 * updates, at the update where the run's largest error was met, and the first update with an error
 * besides. Immutable.
 */
public final class ErrorCurve {
    private final long lastCompared;
    private final long width;
    private final long[][] updates;
    private final double[][] errors;
    private final long[] firstUpdate;
    private final double[] firstError;

    ErrorCurve(long lastCompared, long width, long[][] updates, double[][] errors, long[] firstUpdate,
            double[] firstError) {
        this.lastCompared = lastCompared;
        this.width = width;
        this.updates = updates;
        this.errors = errors;
        this.firstUpdate = firstUpdate;
        this.firstError = firstError;
    }

    /** The last update with compared values. */
    public long lastCompared() {
        return lastCompared;
    }

    /** Updates per kept point: 1 when every update is kept. */
    public long width() {
        return width;
    }

    /** A point of the curve. */
    interface PointConsumer {
        void accept(long update, double error);
    }

    /**
     * The points of {@code group} from update 1 on, in update order: the kept ones, and the
     * group's first update with an error when merging left it without a point of its own.
     */
    void forEachPoint(FieldGroup group, PointConsumer consumer) {
        int g = group.ordinal();
        boolean firstPending = width > 1 && firstUpdate[g] >= 1;
        for (int i = 0; i < updates[g].length; i++) {
            long update = updates[g][i];
            if (firstPending && firstUpdate[g] <= update) {
                firstPending = false;
                if (firstUpdate[g] < update) {
                    consumer.accept(firstUpdate[g], firstError[g]);
                }
            }
            if (update >= 1) {
                consumer.accept(update, errors[g][i]);
            }
        }
    }

    /** Every error kept, of every group (update 0 included), for the range of an axis. */
    double[] allErrors() {
        double[] all = new double[0];
        for (double[] group : errors) {
            int from = all.length;
            all = Arrays.copyOf(all, from + group.length);
            System.arraycopy(group, 0, all, from, group.length);
        }
        return all;
    }

    /**
     * Updates 1..{@link #lastCompared()} cut into at most {@code buckets} equal runs (the last may
     * be shorter), each with the largest error per group of the points in it.
     */
    public List<DiffReport.Bucket> growth(int buckets) {
        long n = lastCompared;
        List<DiffReport.Bucket> result = new ArrayList<>();
        if (n == 0 || buckets < 1) {
            return result;
        }
        long runWidth = (n + buckets - 1) / buckets;
        for (long from = 1; from <= n; from += runWidth) {
            result.add(new DiffReport.Bucket(from, Math.min(n, from + runWidth - 1),
                    new double[FieldGroup.values().length]));
        }
        for (FieldGroup group : FieldGroup.values()) {
            forEachPoint(group, (update, error) -> {
                if (update <= n) {
                    double[] max = result.get((int) ((update - 1) / runWidth)).maxErrors();
                    max[group.ordinal()] = Math.max(max[group.ordinal()], error);
                }
            });
        }
        return result;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof ErrorCurve c && lastCompared == c.lastCompared && width == c.width
                && Arrays.deepEquals(updates, c.updates) && Arrays.deepEquals(errors, c.errors)
                && Arrays.equals(firstUpdate, c.firstUpdate) && Arrays.equals(firstError, c.firstError);
    }

    @Override
    public int hashCode() {
        return Long.hashCode(lastCompared) * 31 + Arrays.deepHashCode(errors);
    }

    @Override
    public String toString() {
        return "ErrorCurve(last " + lastCompared + ", width " + width + ")";
    }
}
