package spacetow.trace.diff;

import com.fasterxml.jackson.core.JsonGenerator;
import java.io.IOException;
import java.util.List;

/**
 * The story keys of the diff JSON (docs/golden.md, "diff JSON"): {@code outcomes},
 * {@code timeline}, {@code firstNumericDivergence} and {@code bodies}, bounded like the rest.
 */
final class StoryJson {
    /** Timeline events and bodies listed at most; the counts cover all. */
    static final int LISTED = 100;

    private StoryJson() {
    }

    static void write(JsonGenerator g, DiffReport.Story s) throws IOException {
        g.writeObjectFieldStart("outcomes");
        outcome(g, "expected", s.expected());
        outcome(g, "actual", s.actual());
        g.writeBooleanField("sameEnd", s.expected().sameEnd(s.actual()));
        g.writeEndObject();
        timeline(g, s.timeline());
        g.writeFieldName("firstNumericDivergence");
        DiffJson.difference(g, s.firstValue());
        bodies(g, s.differing());
        g.writeFieldName("firstContactDifference");
        DiffJson.difference(g, s.firstContact());
    }

    private static void outcome(JsonGenerator g, String name, RunOutcome o) throws IOException {
        g.writeObjectFieldStart(name);
        g.writeStringField("status", o.status().key());
        g.writeNumberField("update", o.update());
        g.writeNumberField("time", o.time());
        g.writeNumberField("fuelUsed", o.fuelUsed());
        g.writeNumberField("crashes", o.crashes());
        g.writeNumberField("respawns", o.respawns());
        g.writeStringField("detail", o.detail());
        g.writeEndObject();
    }

    private static void timeline(JsonGenerator g, EventTimeline t) throws IOException {
        g.writeObjectFieldStart("timeline");
        g.writeNumberField("matched", t.matched());
        g.writeNumberField("identical", t.identical());
        g.writeNumberField("onlyExpected", t.onlyExpected());
        g.writeNumberField("onlyActual", t.onlyActual());
        g.writeArrayFieldStart("events");
        int n = 0;
        for (EventTimeline.Entry e : t.entries()) {
            if (e.matched() && e.sameJson() || n++ >= LISTED) {
                continue;
            }
            g.writeStartObject();
            g.writeStringField("side", e.side());
            g.writeStringField("event", e.identity());
            g.writeNumberField("expectedUpdate", e.expectedUpdate());
            g.writeNumberField("actualUpdate", e.actualUpdate());
            g.writeNumberField("shift", e.matched() ? e.shift() : 0);
            g.writeEndObject();
        }
        g.writeEndArray();
        g.writeEndObject();
    }

    private static void bodies(JsonGenerator g, List<BodyErrors> bodies) throws IOException {
        g.writeArrayFieldStart("bodies");
        for (int i = 0; i < Math.min(LISTED, bodies.size()); i++) {
            BodyErrors b = bodies.get(i);
            g.writeStartObject();
            g.writeNumberField("id", b.id());
            g.writeStringField("body", b.label());
            g.writeNumberField("firstDivergent", b.firstDivergent());
            g.writeNumberField("divergentValues", b.divergentValues());
            g.writeObjectFieldStart("maxError");
            for (FieldGroup group : FieldGroup.values()) {
                g.writeNumberField(group.key(), b.maxErrors()[group.ordinal()]);
            }
            g.writeEndObject();
            g.writeStringField("presence", b.presence());
            g.writeEndObject();
        }
        g.writeEndArray();
    }
}
