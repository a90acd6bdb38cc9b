package spacetow.trace.diff;

import java.util.List;
import java.util.Locale;
import spacetow.trace.diff.Difference.Kind;

/**
 * The report for a person, bounded whatever the size of the diff: the verdict, then the story
 * ({@link StoryText}: outcomes, aligned events, first numeric divergence, bodies), the first
 * divergence of any kind when it is not that value, the summary per field group, the first few
 * other differences, the error growth in ten steps, and metadata in a section of its own.
 */
public final class DiffText {
    /**
     * The most lines a report has, whatever the size of the diff: the story (outcomes, up to
     * {@link StoryText#SHOWN_EVENTS} events, the first value, up to {@link StoryText#SHOWN_BODIES}
     * bodies) and the numbers (groups, {@link #SHOWN} other differences, the growth).
     */
    public static final int MAX_LINES = 70;
    /** Non-value differences shown; the rest are counted. */
    static final int SHOWN = 8;
    /** Points of the growth curve. */
    static final int GROWTH_STEPS = 10;
    /** Longest event text shown before it is cut. */
    static final int EVENT_WIDTH = 160;

    private DiffText() {
    }

    public static String render(DiffReport r) {
        StringBuilder sb = new StringBuilder();
        String mode = r.tolerance().isExact() ? "exact mode" : "tolerance mode";
        if (r.same()) {
            sb.append("same (").append(mode).append("): ").append(r.expectedName()).append(" and ").append(r.actualName())
                    .append(", ").append(r.comparedStates()).append(" states compared\n");
            metadata(sb, r);
            notes(sb, r);
            return sb.toString();
        }
        sb.append("traces differ (").append(mode).append("): expected ").append(r.expectedName()).append(", actual ")
                .append(r.actualName()).append('\n');
        StoryText.render(sb, r);
        if (r.first() != r.story().firstValue() && r.first().kind() != Kind.METADATA) {
            first(sb, r.first());
        }
        if (r.story().firstContact() != null && r.story().firstContact() != r.first()) {
            firstContact(sb, r.story().firstContact());
        }
        summary(sb, r);
        listed(sb, r);
        growth(sb, r);
        metadata(sb, r);
        notes(sb, r);
        return sb.toString();
    }

    /**
     * The story in one line, for tables and JUnit failure messages: how each run ended, how many
     * events differ, and the first divergence (a value's with its distance in ulps).
     */
    public static String summary(DiffReport r) {
        return StoryText.summary(r);
    }

    /** "first divergence: update 318 (t = 6.360 s), body 1 (ship), field vx" and the values. */
    static void first(StringBuilder sb, Difference d) {
        sb.append("first divergence: ").append(d.kind() == Kind.VALUE ? "" : d.kind().key() + " at ").append(d.where())
                .append('\n');
        sb.append("  expected ").append(cut(d.expected())).append(d.expectedHex().isEmpty() ? "" : "  " + d.expectedHex())
                .append('\n');
        sb.append("  actual   ").append(cut(d.actual())).append(d.actualHex().isEmpty() ? "" : "  " + d.actualHex())
                .append('\n');
        if (d.kind() == Kind.VALUE) {
            sb.append("  error    ").append(Numbers.error(d.error())).append(" (").append(StoryText.ulps(d)).append(")\n");
        }
    }

    /** "first contact that differs: update 318 (t = 6.360 s), body 0 (scene #0) - 1 (ship), field contact #1 normalImpulse". */
    private static void firstContact(StringBuilder sb, Difference d) {
        sb.append("first contact that differs: ").append(d.where()).append('\n');
        sb.append("  expected ").append(cut(d.expected())).append(d.expectedHex().isEmpty() ? "" : "  " + d.expectedHex())
                .append('\n');
        sb.append("  actual   ").append(cut(d.actual())).append(d.actualHex().isEmpty() ? "" : "  " + d.actualHex())
                .append('\n');
    }

    private static void summary(StringBuilder sb, DiffReport r) {
        sb.append(String.format(Locale.ROOT, "summary: %d of %d updates differ (first %d, last %d); %d values beyond %s%n",
                r.divergentUpdates(), Math.max(r.expectedUpdates(), r.actualUpdates()), r.firstDivergentUpdate(),
                r.lastDivergentUpdate(), r.count(Kind.VALUE), r.tolerance().isExact() ? "exact" : "tolerance"));
        if (r.expectedUpdates() != r.actualUpdates()) {
            sb.append(String.format(Locale.ROOT, "  length: expected %d updates, actual %d%n", r.expectedUpdates(),
                    r.actualUpdates()));
        }
        sb.append(String.format(Locale.ROOT, "  %-16s %-11s %-9s %-8s %-14s %s%n", "group", "max error", "values",
                "update", "body", "field"));
        for (DiffReport.GroupSummary g : r.groups()) {
            Difference w = g.worst();
            sb.append(String.format(Locale.ROOT, "  %-16s %-11s %-9d %-8s %-14s %s%n", g.group().key(),
                    Numbers.error(g.maxError()), g.divergentValues(), w == null ? "-" : Long.toString(w.update()),
                    w == null ? "-" : w.body(), w == null ? "-" : w.field()));
        }
        sb.append(String.format(Locale.ROOT,
                "  bodies: %d appeared, %d disappeared, %d changed; events: %d missing, %d extra, %d changed%n",
                r.count(Kind.BODY_APPEARED), r.count(Kind.BODY_DISAPPEARED), r.count(Kind.BODY_CHANGED),
                r.count(Kind.EVENT_MISSING), r.count(Kind.EVENT_EXTRA), r.count(Kind.EVENT_CHANGED)));
        long other = r.count(Kind.INPUT) + r.count(Kind.HASH) + r.count(Kind.KEYFRAME) + r.count(Kind.CONTACT);
        if (other > 0) {
            sb.append(String.format(Locale.ROOT, "  inputs: %d differ; hashes alone: %d; keyframes: %d differ%s%n",
                    r.count(Kind.INPUT), r.count(Kind.HASH), r.count(Kind.KEYFRAME),
                    r.count(Kind.CONTACT) > 0 ? "; contacts differ" : ""));
        }
    }

    private static void metadata(StringBuilder sb, DiffReport r) {
        if (r.metadata().isEmpty()) {
            return;
        }
        sb.append("metadata (").append(r.options().strictMetadata() ? "compared: --strict-metadata"
                : "not compared; --strict-metadata makes it count").append(r.options().ignore().isEmpty() ? ""
                        : "; ignored: " + String.join(", ", r.options().ignore())).append("):\n");
        for (Difference d : r.metadata()) {
            sb.append("  metadata ").append(d.field()).append(": expected ").append(cut(d.expected())).append(", actual ")
                    .append(cut(d.actual())).append('\n');
        }
    }

    private static void listed(StringBuilder sb, DiffReport r) {
        List<Difference> listed = r.listed();
        if (listed.isEmpty()) {
            return;
        }
        long total = r.total() - r.count(Kind.VALUE) - r.count(Kind.METADATA);
        sb.append("other differences (").append(Math.min(SHOWN, listed.size())).append(" of ").append(total)
                .append("):\n");
        for (int i = 0; i < Math.min(SHOWN, listed.size()); i++) {
            Difference d = listed.get(i);
            sb.append("  ").append(d.kind().key()).append(" at ").append(d.where()).append(": expected ")
                    .append(cut(d.expected())).append(", actual ").append(cut(d.actual())).append('\n');
        }
    }

    private static void growth(StringBuilder sb, DiffReport r) {
        List<DiffReport.Bucket> buckets = r.growth(GROWTH_STEPS);
        if (buckets.isEmpty()) {
            return;
        }
        sb.append("error growth (largest absolute error per field group):\n");
        sb.append(String.format(Locale.ROOT, "  %-13s %-11s %-11s %-11s %s%n", "updates", "position", "angle",
                "velocity", "angularVelocity"));
        for (DiffReport.Bucket b : buckets) {
            double[] m = b.maxErrors();
            sb.append(String.format(Locale.ROOT, "  %-13s %-11s %-11s %-11s %s%n", b.from() + "-" + b.to(),
                    Numbers.error(m[0]), Numbers.error(m[1]), Numbers.error(m[2]), Numbers.error(m[3])));
        }
    }

    private static void notes(StringBuilder sb, DiffReport r) {
        for (String note : r.notes()) {
            sb.append("note: ").append(note).append('\n');
        }
    }

    private static String cut(String text) {
        return text.length() <= EVENT_WIDTH ? text : text.substring(0, EVENT_WIDTH) + "...";
    }
}
