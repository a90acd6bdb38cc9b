package spacetow.trace.diff;

import java.util.Arrays;

/**
 * The largest error of each field group at each compared update, grown as a diff walks the
 * updates (the length of the runs is known only at their end): the growth curve and the plot.
 * It takes 8 bytes per group and update, the one part of a diff's memory that grows with the run.
 */
final class ErrorSeries {
    private double[][] errors = new double[FieldGroup.values().length][0];

    /** Raises the error of group {@code group} at update {@code update} to {@code error} when larger. */
    void max(int group, long update, double error) {
        if (update >= errors[group].length) {
            int size = (int) Math.max(update + 1, Math.min(Integer.MAX_VALUE - 8, 2L * errors[group].length));
            for (int g = 0; g < errors.length; g++) {
                errors[g] = Arrays.copyOf(errors[g], size);
            }
        }
        errors[group][(int) update] = Math.max(errors[group][(int) update], error);
    }

    /** {@code [group][k]} for updates 0 to {@code last} (0 where nothing was compared). */
    double[][] upTo(long last) {
        double[][] result = new double[errors.length][];
        for (int g = 0; g < errors.length; g++) {
            result[g] = Arrays.copyOf(errors[g], (int) Math.max(0, last) + 1);
        }
        return result;
    }
}
