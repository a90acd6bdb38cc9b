package spacetow.trace.diff;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.StreamWriteFeature;
import java.io.IOException;
import java.io.StringWriter;
import java.io.UncheckedIOException;
import java.util.List;
import spacetow.trace.diff.Difference.Kind;

/**
 * The report for machines (schema in docs/golden.md, "diff JSON"): one object, keys in a fixed
 * order, the story first ({@link StoryJson}), bounded in size like the text (at most {@link DiffReport#LISTED} listed differences and
 * {@link #GROWTH_POINTS} growth points). Non-finite numbers are written as the strings "NaN",
 * "Infinity" (Jackson's default), so the output stays valid JSON.
 */
public final class DiffJson {
    /** Identifies the layout; raised on any incompatible change. */
    public static final String SCHEMA = "spacetow.diff/2";
    /** Points of the growth curve. */
    public static final int GROWTH_POINTS = 50;

    /** The shortest-form double writer: the same digits on every JDK, like the text report. */
    private static final JsonFactory FACTORY = JsonFactory.builder().enable(StreamWriteFeature.USE_FAST_DOUBLE_WRITER).build();

    private DiffJson() {
    }

    public static String render(DiffReport r) {
        StringWriter out = new StringWriter();
        try (JsonGenerator g = FACTORY.createGenerator(out)) {
            g.useDefaultPrettyPrinter();
            write(g, r);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write the diff report", e);
        }
        return out + "\n";
    }

    /** The report as one JSON object on {@code g} (for reports that embed diffs). */
    public static void write(JsonGenerator g, DiffReport r) throws IOException {
        g.writeStartObject();
        g.writeStringField("schema", SCHEMA);
        g.writeStringField("expected", r.expectedName());
        g.writeStringField("actual", r.actualName());
        g.writeBooleanField("same", r.same());
        tolerance(g, r.tolerance());
        g.writeBooleanField("strictMetadata", r.options().strictMetadata());
        g.writeArrayFieldStart("ignored");
        for (String field : r.options().ignore()) {
            g.writeString(field);
        }
        g.writeEndArray();
        g.writeObjectFieldStart("updates");
        g.writeNumberField("expected", r.expectedUpdates());
        g.writeNumberField("actual", r.actualUpdates());
        g.writeNumberField("statesCompared", r.comparedStates());
        g.writeNumberField("diverged", r.divergentUpdates());
        g.writeNumberField("firstDiverged", r.firstDivergentUpdate());
        g.writeNumberField("lastDiverged", r.lastDivergentUpdate());
        g.writeEndObject();
        StoryJson.write(g, r.story());
        g.writeFieldName("firstDivergence");
        difference(g, r.first());
        g.writeObjectFieldStart("counts");
        for (Kind kind : Kind.values()) {
            g.writeNumberField(kind.key(), r.count(kind));
        }
        g.writeEndObject();
        g.writeArrayFieldStart("groups");
        for (DiffReport.GroupSummary s : r.groups()) {
            g.writeStartObject();
            g.writeStringField("group", s.group().key());
            g.writeNumberField("maxError", s.maxError());
            g.writeNumberField("divergentValues", s.divergentValues());
            g.writeFieldName("worst");
            difference(g, s.worst());
            g.writeEndObject();
        }
        g.writeEndArray();
        differences(g, "metadata", r.metadata());
        differences(g, "differences", r.listed());
        g.writeNumberField("differencesOmitted", r.total() - r.count(Kind.VALUE) - r.count(Kind.METADATA)
                - r.listed().size());
        growth(g, r.growth(GROWTH_POINTS));
        g.writeArrayFieldStart("notes");
        for (String note : r.notes()) {
            g.writeString(note);
        }
        g.writeEndArray();
        g.writeEndObject();
    }

    private static void tolerance(JsonGenerator g, Tolerance t) throws IOException {
        g.writeStringField("mode", t.isExact() ? "exact" : "tolerance");
        g.writeFieldName("tolerance");
        if (t.isExact()) {
            g.writeNull();
            return;
        }
        g.writeStartObject();
        for (FieldGroup group : FieldGroup.values()) {
            g.writeObjectFieldStart(group.key());
            g.writeNumberField("absolute", t.absolute(group));
            g.writeNumberField("relative", t.relative(group));
            g.writeEndObject();
        }
        g.writeEndObject();
    }

    private static void differences(JsonGenerator g, String name, List<Difference> list) throws IOException {
        g.writeArrayFieldStart(name);
        for (Difference d : list) {
            difference(g, d);
        }
        g.writeEndArray();
    }

    static void difference(JsonGenerator g, Difference d) throws IOException {
        if (d == null) {
            g.writeNull();
            return;
        }
        g.writeStartObject();
        g.writeStringField("kind", d.kind().key());
        g.writeNumberField("update", d.update());
        g.writeNumberField("time", d.time());
        g.writeStringField("body", d.body());
        g.writeStringField("field", d.field());
        g.writeStringField("expected", d.expected());
        g.writeStringField("actual", d.actual());
        if (!d.expectedHex().isEmpty()) {
            g.writeStringField("expectedHex", d.expectedHex());
            g.writeStringField("actualHex", d.actualHex());
            g.writeNumberField("error", d.error());
            g.writeNumberField("ulps", d.ulps());
        }
        g.writeEndObject();
    }

    private static void growth(JsonGenerator g, List<DiffReport.Bucket> buckets) throws IOException {
        g.writeArrayFieldStart("growth");
        for (DiffReport.Bucket b : buckets) {
            g.writeStartObject();
            g.writeNumberField("from", b.from());
            g.writeNumberField("to", b.to());
            for (FieldGroup group : FieldGroup.values()) {
                g.writeNumberField(group.key(), b.maxErrors()[group.ordinal()]);
            }
            g.writeEndObject();
        }
        g.writeEndArray();
    }
}
