package spacetow.trace.diff;

/**
 * One body's part in a diff: the largest error of each field group while the body was in both
 * traces, and where it stopped being in both. A body one trace no longer has is reported as
 * "removed at update N in B", never as a zero error.
 *
 * @param id the body id
 * @param label "9 (debris #1)"
 * @param maxErrors largest absolute error per {@link FieldGroup} ordinal, over the updates it was in both
 * @param firstDivergent the first update any of its values was beyond the tolerance, 0 if none
 * @param divergentValues its values beyond the tolerance
 * @param presence "" when it is in both wherever either has it, else "removed at update N in B",
 *     "removed at update N in A", "only in A from update N", "only in B from update N", or
 *     "changed role or type at update N"
 */
public record BodyErrors(int id, String label, double[] maxErrors, long firstDivergent, long divergentValues,
        String presence) {
    public BodyErrors {
        maxErrors = maxErrors.clone();
    }

    /** Whether anything about this body differs. */
    public boolean differs() {
        return divergentValues > 0 || !presence.isEmpty();
    }

    /** The largest error over every group. */
    public double maxError() {
        double m = 0.0;
        for (double e : maxErrors) {
            m = Math.max(m, e);
        }
        return m;
    }
}
