package spacetow.trace.diff;

import java.util.List;
import java.util.Locale;

/**
 * The diff as a self-contained HTML fragment (no external files, scripts or fonts, so a CI
 * artifact opens anywhere): the outcomes, the aligned event timeline, the first numeric
 * divergence, the bodies that differ and the error growth drawn as an inline SVG on a log scale.
 * {@link HtmlPage} wraps fragments into a page. Every text from a trace is escaped.
 */
public final class DiffHtml {
    private DiffHtml() {
    }

    /** One report as a {@code <section>} with id {@code id}. */
    public static String section(DiffReport r, String id) {
        StringBuilder sb = new StringBuilder();
        sb.append("<section class=\"diff\" id=\"").append(HtmlPage.escape(id)).append("\">\n");
        sb.append("<h2>").append(HtmlPage.escape(r.expectedName())).append(" &rarr; ")
                .append(HtmlPage.escape(r.actualName())).append("</h2>\n");
        sb.append("<p class=\"verdict ").append(r.same() ? "same\">same" : "differ\">differ").append(" (")
                .append(r.tolerance().isExact() ? "exact" : "tolerance").append(" mode): ")
                .append(HtmlPage.escape(DiffText.summary(r))).append("</p>\n");
        outcomes(sb, r.story());
        timeline(sb, r.story().timeline());
        firstDivergence(sb, r);
        bodies(sb, r.story());
        sb.append("<h3>Error growth</h3>\n").append(ErrorSvg.render(r));
        metadata(sb, r);
        sb.append("</section>\n");
        return sb.toString();
    }

    private static void outcomes(StringBuilder sb, DiffReport.Story s) {
        sb.append("<h3>Outcome</h3>\n<table class=\"outcomes\"><tr><th>run</th><th>status</th><th>update</th>"
                + "<th>time</th><th>fuel used</th><th>crashes</th><th>respawns</th><th>detail</th></tr>\n");
        outcome(sb, "A", s.expected());
        outcome(sb, "B", s.actual());
        sb.append("</table>\n");
    }

    private static void outcome(StringBuilder sb, String name, RunOutcome o) {
        sb.append("<tr><td>").append(name).append("</td><td>").append(o.status().key()).append("</td><td>")
                .append(o.update()).append("</td><td>").append(Numbers.seconds(o.time())).append("</td><td>")
                .append(String.format(Locale.ROOT, "%.3f", o.fuelUsed())).append("</td><td>").append(o.crashes())
                .append("</td><td>").append(o.respawns()).append("</td><td>").append(HtmlPage.escape(o.detail()))
                .append("</td></tr>\n");
    }

    private static void timeline(StringBuilder sb, EventTimeline t) {
        sb.append("<h3>Event timeline</h3>\n<p>").append(t.matched()).append(" matched (").append(t.identical())
                .append(" identical), ").append(t.onlyExpected()).append(" only in A, ").append(t.onlyActual())
                .append(" only in B; fuel_used left out.</p>\n");
        sb.append("<table class=\"timeline\"><tr><th>update A</th><th>update B</th><th>shift</th><th>event</th></tr>\n");
        for (EventTimeline.Entry e : t.entries()) {
            String cls = e.matched() ? (e.sameJson() ? "identical" : "shifted") : e.side();
            sb.append("<tr class=\"").append(cls).append("\"><td>").append(e.expectedUpdate() > 0 ? e.expectedUpdate() : "-")
                    .append("</td><td>").append(e.actualUpdate() > 0 ? e.actualUpdate() : "-").append("</td><td>")
                    .append(!e.matched() ? (e.expectedUpdate() > 0 ? "only in A" : "only in B")
                            : e.sameJson() ? "" : String.format(Locale.ROOT, "%+d", e.shift()))
                    .append("</td><td>").append(HtmlPage.escape(e.identity())).append("</td></tr>\n");
        }
        sb.append("</table>\n");
    }

    private static void firstDivergence(StringBuilder sb, DiffReport r) {
        sb.append("<h3>First divergence</h3>\n");
        Difference d = r.story().firstValue() != null ? r.story().firstValue() : r.first();
        if (d == null) {
            sb.append("<p class=\"first\">none</p>\n");
            return;
        }
        sb.append("<table class=\"first\"><tr><th>where</th><td>").append(HtmlPage.escape(d.describeKindAndWhere()))
                .append("</td></tr>\n<tr><th>expected</th><td>").append(HtmlPage.escape(d.expected())).append(' ')
                .append(d.expectedHex()).append("</td></tr>\n<tr><th>actual</th><td>").append(HtmlPage.escape(d.actual()))
                .append(' ').append(d.actualHex()).append("</td></tr>\n");
        if (d.kind() == Difference.Kind.VALUE) {
            sb.append("<tr><th>error</th><td>").append(Numbers.error(d.error())).append(" (")
                    .append(StoryText.ulps(d)).append(")</td></tr>\n");
        }
        sb.append("</table>\n");
    }

    private static void bodies(StringBuilder sb, DiffReport.Story s) {
        List<BodyErrors> differing = s.differing();
        sb.append("<h3>Bodies</h3>\n<p>").append(differing.size()).append(" of ").append(s.bodies().size())
                .append(" differ (largest error per field group while in both traces).</p>\n");
        if (differing.isEmpty()) {
            return;
        }
        sb.append("<table class=\"bodies\"><tr><th>body</th><th>first</th>");
        for (FieldGroup g : FieldGroup.values()) {
            sb.append("<th>").append(g.key()).append("</th>");
        }
        sb.append("<th>presence</th></tr>\n");
        for (BodyErrors b : differing) {
            sb.append("<tr><td>").append(HtmlPage.escape(b.label())).append("</td><td>")
                    .append(b.firstDivergent() == 0 ? "-" : Long.toString(b.firstDivergent())).append("</td>");
            for (double e : b.maxErrors()) {
                sb.append("<td>").append(Numbers.error(e)).append("</td>");
            }
            sb.append("<td>").append(HtmlPage.escape(b.presence())).append("</td></tr>\n");
        }
        sb.append("</table>\n");
    }

    private static void metadata(StringBuilder sb, DiffReport r) {
        sb.append("<h3>Metadata</h3>\n");
        if (r.metadata().isEmpty()) {
            sb.append("<p class=\"metadata\">no differences").append(r.options().ignore().isEmpty() ? ""
                    : " (ignored: " + HtmlPage.escape(String.join(", ", r.options().ignore())) + ")").append("</p>\n");
            return;
        }
        sb.append("<p>").append(r.options().strictMetadata() ? "compared (--strict-metadata)"
                : "not compared (--strict-metadata makes it count)").append("</p>\n<table class=\"metadata\">"
                        + "<tr><th>field</th><th>expected</th><th>actual</th></tr>\n");
        for (Difference d : r.metadata()) {
            sb.append("<tr><td>").append(HtmlPage.escape(d.field())).append("</td><td>")
                    .append(HtmlPage.escape(d.expected())).append("</td><td>").append(HtmlPage.escape(d.actual()))
                    .append("</td></tr>\n");
        }
        sb.append("</table>\n");
    }
}
