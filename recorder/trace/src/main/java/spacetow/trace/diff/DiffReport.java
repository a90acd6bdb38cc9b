package spacetow.trace.diff;

import java.util.List;

/**
 * What {@link TraceDiff} found: the first divergence, a bounded list of the differences that are
 * not single values (bodies, events, inputs, keyframes, hashes, length), every metadata
 * difference, counts per kind, the worst value per field group, and the error curve (bounded:
 * {@link ErrorCurve}). Rendered by {@link DiffText}, {@link DiffJson} and {@link DiffPlot}.
 *
 * @param expectedName the expected trace's name in reports (its path)
 * @param actualName the actual trace's name
 * @param options the comparison used: tolerance, metadata strictness, ignored fields
 * @param deltaT simulated seconds per update (of the expected trace)
 * @param expectedUpdates updates the expected trace lasts
 * @param actualUpdates updates the actual trace lasts
 * @param comparedStates updates whose {@code /state} was compared (present in both)
 * @param first the first divergence, or null when the traces are the same (metadata only
 *     differences: the first of them)
 * @param metadata every run metadata difference
 * @param listed the first {@link #LISTED} differences other than values and metadata, in update order
 * @param counts differences per {@link Difference.Kind}, by ordinal
 * @param groups the worst value per {@link FieldGroup}, by ordinal
 * @param divergentUpdates updates with at least one difference
 * @param firstDivergentUpdate the first of them, 0 if none
 * @param lastDivergentUpdate the last of them, 0 if none
 * @param notes differences that do not count (the engine version), for a person
 * @param errors the largest absolute error of each group over the bodies present in both traces, by
 *     update, kept in a bounded number of points ({@link ErrorCurve})
 * @param story how each run ended, the aligned events, the first value divergence and every body's errors
 */
public record DiffReport(String expectedName, String actualName, DiffOptions options, double deltaT,
        long expectedUpdates, long actualUpdates, long comparedStates, Difference first, List<Difference> metadata,
        List<Difference> listed, long[] counts, List<GroupSummary> groups, long divergentUpdates,
        long firstDivergentUpdate, long lastDivergentUpdate, List<String> notes, ErrorCurve errors, Story story) {
    /** At most this many non-value differences are kept for listing; the counts cover all. */
    public static final int LISTED = 100;

    /**
     * The story of a diff, told before the numbers.
     *
     * @param expected how run A ended
     * @param actual how run B ended
     * @param timeline the events of both, aligned
     * @param firstValue the first value beyond the tolerance (with its distance in ulps), or null
     * @param bodies every body seen, in id order
     * @param firstContact the first contact point that differs, when both traces have contacts
     *     (exact mode), or null
     */
    public record Story(RunOutcome expected, RunOutcome actual, EventTimeline timeline, Difference firstValue,
            List<BodyErrors> bodies, Difference firstContact) {
        public Story {
            bodies = List.copyOf(bodies);
        }

        /** The bodies with any difference. */
        public List<BodyErrors> differing() {
            return bodies.stream().filter(BodyErrors::differs).toList();
        }
    }

    public Tolerance tolerance() {
        return options.tolerance();
    }

    /**
     * The worst value of one field group.
     *
     * @param group the group
     * @param maxError the largest absolute error over every compared value of the group
     * @param worst the value difference with that error (the first, on ties), or null when the
     *     group has no divergent value
     * @param divergentValues values of the group beyond the tolerance (exact mode: with other bits)
     */
    public record GroupSummary(FieldGroup group, double maxError, Difference worst, long divergentValues) {
    }

    /**
     * The largest error of each group over updates {@code from..to}: one point of the growth curve.
     *
     * @param maxErrors by {@link FieldGroup} ordinal
     */
    public record Bucket(long from, long to, double[] maxErrors) {
        /** The largest error over every group. */
        public double maxError() {
            double m = 0.0;
            for (double e : maxErrors) {
                m = Math.max(m, e);
            }
            return m;
        }
    }

    /**
     * Whether nothing that counts differs: no state, input, event or length difference, and no
     * metadata difference either when metadata is strict.
     */
    public boolean same() {
        return first == null || first.kind() == Difference.Kind.METADATA && !options.strictMetadata();
    }

    /** Whether the only differences are in metadata that does not count here. */
    public boolean onlyMetadataDiffers() {
        return first != null && same();
    }

    public long count(Difference.Kind kind) {
        return counts[kind.ordinal()];
    }

    /** Differences of every kind. */
    public long total() {
        long n = 0;
        for (long c : counts) {
            n += c;
        }
        return n;
    }

    /** The last update with compared values. */
    public long lastCompared() {
        return errors.lastCompared();
    }

    /**
     * The growth curve: updates 1..{@link #lastCompared()} cut into at most {@code buckets}
     * equal runs (the last may be shorter), each with its largest error per group.
     */
    public List<Bucket> growth(int buckets) {
        return errors.growth(buckets);
    }
}
