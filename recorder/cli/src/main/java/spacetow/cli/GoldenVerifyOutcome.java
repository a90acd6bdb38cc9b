package spacetow.cli;

import com.fasterxml.jackson.core.JsonGenerator;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import spacetow.golden.GoldenRepo;
import spacetow.golden.GoldenResult;
import spacetow.trace.diff.DiffHtml;
import spacetow.trace.diff.DiffJson;
import spacetow.trace.diff.HtmlPage;

/**
 * What one {@code golden verify} found, in each of its report forms: the text table and failure
 * reports, the JSON object (schema {@value #SCHEMA}), the JUnit cases and the HTML body.
 *
 * @param orphans files in golden/ the manifest does not list
 * @param unreviewed pending goldens found in CI, where they fail the run
 * @param pending pending goldens left after the run (outside CI), for the closing note
 */
record GoldenVerifyOutcome(GoldenRepo repo, List<GoldenResult> results, List<String> orphans, List<String> unreviewed,
        List<String> pending, boolean ci, String shard, double seconds) {
    static final String SCHEMA = "spacetow.golden-verify/1";
    static final String ORPHANS_CASE = "golden/ holds only manifest entries";
    static final String PENDING_CASE = "no unreviewed pending goldens";

    boolean passed() {
        return failed() == 0 && orphans.isEmpty() && unreviewed.isEmpty();
    }

    long failed() {
        return results.stream().filter(r -> !r.ok()).count();
    }

    String text() {
        StringWriter text = new StringWriter();
        PrintWriter out = new PrintWriter(text);
        table(out);
        for (GoldenResult r : results) {
            if (!r.ok()) {
                out.println();
                out.print(r.details());
            }
        }
        for (String orphan : orphans) {
            out.println();
            out.println("golden/" + orphan + " is not in the manifest: " + (orphan.endsWith(".partial")
                    || orphan.endsWith(".new") ? "left by an interrupted update; delete it or run golden update"
                    : "add a manifest entry for it or delete it"));
        }
        closing(out);
        out.flush();
        return text.toString();
    }

    private void closing(PrintWriter out) {
        List<String> failedNames = new ArrayList<>();
        results.stream().filter(r -> !r.ok() && r.status() != GoldenResult.Status.BROKEN)
                .forEach(r -> failedNames.add(r.entry().name()));
        if (ci && !failedNames.isEmpty()) {
            out.println();
            out.println("would be pending (CI: nothing written to golden/): " + String.join(", ", failedNames));
        }
        if (!unreviewed.isEmpty()) {
            out.println();
            out.println("unreviewed pending goldens in golden/.pending/ (CI fails until they are accepted or rejected): "
                    + String.join(", ", unreviewed));
        }
        if (!ci && !pending.isEmpty()) {
            out.println();
            out.println("pending: " + String.join(", ", pending) + " (./spacetow golden review, or golden accept|reject"
                    + " NAME...|--all)");
        }
        out.printf(Locale.ROOT, "%ngolden: %d of %d ok%s%s%s, %.1f s%n", results.size() - failed(), results.size(),
                shard == null ? "" : " (shard " + shard + ")",
                orphans.isEmpty() ? "" : ", " + orphans.size() + " file(s) not in the manifest",
                unreviewed.isEmpty() ? "" : ", " + unreviewed.size() + " unreviewed pending", seconds);
    }

    private void table(PrintWriter out) {
        int width = "GOLDEN".length();
        for (GoldenResult r : results) {
            width = Math.max(width, r.entry().label().length());
        }
        int updatesWidth = "UPDATES".length();
        for (GoldenResult r : results) {
            updatesWidth = Math.max(updatesWidth, updates(r).length());
        }
        String format = "%-" + width + "s  %" + updatesWidth + "s  %7s  %s%n";
        out.printf(Locale.ROOT, format, "GOLDEN", "UPDATES", "TIME", "RESULT");
        for (GoldenResult r : results) {
            out.printf(Locale.ROOT, format, r.entry().label(), updates(r),
                    GoldenVerifyCommand.seconds(r.millis()), r.ok() ? "ok" : r.status().name() + ": " + r.summary());
        }
    }

    /** "1889", or for a branch the updates after its parent's and their range, "451 (1001..1451)", as verify shows them. */
    private static String updates(GoldenResult r) {
        if (r.updates() == 0) {
            return "-";
        }
        if (!r.entry().isBranch() || r.updates() <= r.entry().branch().at()) {
            return Long.toString(r.updates());
        }
        long at = r.entry().branch().at();
        return (r.updates() - at) + " (" + (at + 1) + ".." + r.updates() + ")";
    }

    String json() {
        return JsonText.object(g -> {
            g.writeStringField("schema", SCHEMA);
            g.writeBooleanField("passed", passed());
            g.writeBooleanField("ci", ci);
            JsonText.string(g, "shard", shard);
            g.writeNumberField("seconds", Math.round(seconds * 1000) / 1000.0);
            g.writeArrayFieldStart("goldens");
            for (GoldenResult r : results) {
                golden(g, r);
            }
            g.writeEndArray();
            strings(g, "orphans", orphans);
            strings(g, "unreviewed", unreviewed);
            strings(g, "pending", pending);
        });
    }

    private void golden(JsonGenerator g, GoldenResult r) throws IOException {
        g.writeStartObject();
        g.writeStringField("name", r.entry().name());
        g.writeStringField("label", r.entry().label());
        g.writeNumberField("level", r.entry().level());
        g.writeStringField("status", r.status().name().toLowerCase(Locale.ROOT));
        g.writeNumberField("updates", r.updates());
        g.writeNumberField("seconds", r.millis() / 1000.0);
        g.writeStringField("summary", r.summary());
        JsonText.string(g, "fresh", r.fresh() == null ? null : repo.relative(r.fresh()));
        g.writeFieldName("diff");
        if (r.report() == null) {
            g.writeNull();
        } else {
            DiffJson.write(g, r.report());
        }
        g.writeEndObject();
    }

    private static void strings(JsonGenerator g, String name, List<String> values) throws IOException {
        g.writeArrayFieldStart(name);
        for (String v : values) {
            g.writeString(v);
        }
        g.writeEndArray();
    }

    List<JUnitXml.Case> junitCases() {
        List<JUnitXml.Case> cases = new ArrayList<>();
        for (GoldenResult r : results) {
            String name = r.entry().label();
            double s = r.millis() / 1000.0;
            cases.add(r.ok() ? JUnitXml.Case.passed(name, "golden", s) : new JUnitXml.Case(name, "golden", s,
                    r.status().name() + ": " + r.summary(), r.details(), r.status() == GoldenResult.Status.BROKEN));
        }
        cases.add(orphans.isEmpty() ? JUnitXml.Case.passed(ORPHANS_CASE, "golden", 0) : new JUnitXml.Case(ORPHANS_CASE,
                "golden", 0, "not in the manifest: " + String.join(", ", orphans), "", false));
        if (ci) {
            cases.add(unreviewed.isEmpty() ? JUnitXml.Case.passed(PENDING_CASE, "golden", 0)
                    : new JUnitXml.Case(PENDING_CASE, "golden", 0, "unreviewed pending goldens: "
                            + String.join(", ", unreviewed), "", false));
        }
        return cases;
    }

    String html() {
        StringBuilder sb = new StringBuilder();
        sb.append("<p class=\"summary ").append(passed() ? "same" : "differ").append("\">golden: ")
                .append(results.size() - failed()).append(" of ").append(results.size()).append(" ok</p>\n");
        sb.append("<table class=\"goldens\"><tr><th>golden</th><th>updates</th><th>result</th><th>summary</th></tr>\n");
        for (GoldenResult r : results) {
            String id = "golden-" + r.entry().name();
            sb.append("<tr><td>").append(r.ok() ? HtmlPage.escape(r.entry().label()) : "<a href=\"#" + HtmlPage.escape(id)
                    + "\">" + HtmlPage.escape(r.entry().label()) + "</a>").append("</td><td>").append(r.updates())
                    .append("</td><td class=\"").append(r.status().name()).append("\">").append(r.status().name())
                    .append("</td><td>").append(HtmlPage.escape(r.summary())).append("</td></tr>\n");
        }
        sb.append("</table>\n");
        for (String orphan : orphans) {
            sb.append("<p class=\"orphan differ\">golden/").append(HtmlPage.escape(orphan))
                    .append(" is not in the manifest</p>\n");
        }
        for (GoldenResult r : results) {
            if (r.report() != null) {
                sb.append(DiffHtml.section(r.report(), "golden-" + r.entry().name()));
            } else if (!r.ok()) {
                sb.append("<section id=\"golden-").append(HtmlPage.escape(r.entry().name())).append("\"><h2>")
                        .append(HtmlPage.escape(r.entry().label())).append("</h2><pre>")
                        .append(HtmlPage.escape(r.details())).append("</pre></section>\n");
            }
        }
        return sb.toString();
    }
}
