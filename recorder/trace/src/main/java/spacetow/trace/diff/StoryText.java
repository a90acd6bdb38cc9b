package spacetow.trace.diff;

import java.util.List;
import java.util.Locale;

/**
 * The story part of the text report, before the numbers: how each run ended, the events of both
 * aligned, the first value that differs with its distance in ulps, and the bodies that differ.
 * Bounded: at most {@link #SHOWN_EVENTS} events and {@link #SHOWN_BODIES} bodies are listed.
 */
final class StoryText {
    static final int SHOWN_EVENTS = 8;
    static final int SHOWN_BODIES = 8;

    private StoryText() {
    }

    static void render(StringBuilder sb, DiffReport r) {
        DiffReport.Story s = r.story();
        outcomes(sb, s);
        timeline(sb, s.timeline());
        if (s.firstValue() != null) {
            sb.append("first numeric divergence: ").append(s.firstValue().where()).append('\n');
            values(sb, s.firstValue());
        }
        bodies(sb, s);
    }

    /** One line: "completed -> crashed (ship hit walls) at update 900; first numeric divergence update 176, ...". */
    static String summary(DiffReport r) {
        DiffReport.Story s = r.story();
        StringBuilder sb = new StringBuilder();
        if (s.expected().sameEnd(s.actual())) {
            sb.append("both ").append(s.expected().status().key()).append(" at update ").append(s.expected().update());
        } else {
            sb.append(s.expected().status().key()).append(" at update ").append(s.expected().update()).append(" -> ")
                    .append(s.actual().status().key()).append(s.actual().detail().isEmpty() ? ""
                            : " (" + s.actual().detail() + ")").append(" at update ").append(s.actual().update());
        }
        EventTimeline t = s.timeline();
        if (!t.same()) {
            sb.append("; events: ").append(t.entries().size() - t.identical()).append(" differ");
        }
        Difference d = s.firstValue() != null ? s.firstValue() : r.first();
        if (d != null) {
            sb.append("; first divergence: ").append(d.kind() == Difference.Kind.VALUE ? "" : d.kind().key() + " at ")
                    .append(d.where());
            if (d.kind() == Difference.Kind.VALUE) {
                sb.append(" (").append(ulps(d)).append(')');
            }
        }
        return sb.toString();
    }

    private static void outcomes(StringBuilder sb, DiffReport.Story s) {
        if (s.expected().sameEnd(s.actual())) {
            sb.append("outcome: both ").append(s.expected().describe()).append('\n');
            if (s.expected().fuelUsed() != s.actual().fuelUsed()) {
                sb.append(String.format(Locale.ROOT, "  fuel used: A %.6f, B %.6f%n", s.expected().fuelUsed(),
                        s.actual().fuelUsed()));
            }
            return;
        }
        sb.append("outcome A: ").append(s.expected().describe()).append('\n');
        sb.append("outcome B: ").append(s.actual().describe()).append('\n');
    }

    private static void timeline(StringBuilder sb, EventTimeline t) {
        long changed = t.matched() - t.identical();
        sb.append("events (fuel_used left out): ").append(t.matched()).append(" matched (").append(t.identical())
                .append(" identical, ").append(changed).append(" shifted or changed), ").append(t.onlyExpected())
                .append(" only in A, ").append(t.onlyActual()).append(" only in B\n");
        if (t.same()) {
            return;
        }
        sb.append(String.format(Locale.ROOT, "  %-9s %-9s %-10s %s%n", "update A", "update B", "shift", "event"));
        int shown = 0;
        long rest = 0;
        for (EventTimeline.Entry e : t.entries()) {
            if (e.matched() && e.sameJson()) {
                continue;
            }
            if (shown == SHOWN_EVENTS) {
                rest++;
                continue;
            }
            shown++;
            String shift = !e.matched() ? (e.expectedUpdate() > 0 ? "only in A" : "only in B")
                    : e.shift() == 0 ? "values" : String.format(Locale.ROOT, "%+d", e.shift());
            sb.append(String.format(Locale.ROOT, "  %-9s %-9s %-10s %s%n", e.expectedUpdate() > 0 ? e.expectedUpdate() : "-",
                    e.actualUpdate() > 0 ? e.actualUpdate() : "-", shift, e.identity()));
        }
        if (rest > 0) {
            sb.append("  ... ").append(rest).append(" more events differ\n");
        }
    }

    /** Both values in decimal and hex, and the error with its distance in ulps. */
    static void values(StringBuilder sb, Difference d) {
        sb.append("  expected ").append(d.expected()).append("  ").append(d.expectedHex()).append('\n');
        sb.append("  actual   ").append(d.actual()).append("  ").append(d.actualHex()).append('\n');
        sb.append("  error    ").append(Numbers.error(d.error())).append(" (").append(ulps(d)).append(")\n");
    }

    static String ulps(Difference d) {
        long u = d.ulps();
        return u < 0 ? "NaN" : u == Long.MAX_VALUE ? "more than 2^63 ulps" : u + (u == 1 ? " ulp" : " ulps");
    }

    private static void bodies(StringBuilder sb, DiffReport.Story s) {
        List<BodyErrors> differing = s.differing();
        if (differing.isEmpty()) {
            return;
        }
        sb.append("bodies (largest error per field group while in both; ").append(differing.size()).append(" of ")
                .append(s.bodies().size()).append(" differ):\n");
        sb.append(String.format(Locale.ROOT, "  %-16s %-7s %-11s %-11s %-11s %-11s %s%n", "body", "first", "position",
                "angle", "velocity", "angularVel", "presence"));
        for (int i = 0; i < Math.min(SHOWN_BODIES, differing.size()); i++) {
            BodyErrors b = differing.get(i);
            double[] m = b.maxErrors();
            sb.append(String.format(Locale.ROOT, "  %-16s %-7s %-11s %-11s %-11s %-11s %s", b.label(),
                    b.firstDivergent() == 0 ? "-" : Long.toString(b.firstDivergent()), Numbers.error(m[0]),
                    Numbers.error(m[1]), Numbers.error(m[2]), Numbers.error(m[3]), b.presence()).stripTrailing())
                    .append('\n');
        }
        if (differing.size() > SHOWN_BODIES) {
            sb.append("  ... ").append(differing.size() - SHOWN_BODIES).append(" more bodies differ\n");
        }
    }
}
