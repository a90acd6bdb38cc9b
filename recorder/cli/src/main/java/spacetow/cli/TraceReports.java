package spacetow.cli;

import com.fasterxml.jackson.core.JsonGenerator;
import java.io.IOException;
import java.nio.file.Path;
import spacetow.trace.Divergence;
import spacetow.trace.ReplayResult;
import spacetow.trace.TraceUpdates;

/** The parts of the replay and verify reports they share: a replay's fields, a divergence, a JUnit case. */
final class TraceReports {
    private TraceReports() {
    }

    /** The fields of one replayed trace (docs/golden.md, "JSON reports"). */
    static void replayFields(JsonGenerator g, Path file, TraceUpdates trace, ReplayResult result) throws IOException {
        g.writeStringField("file", file.toString());
        g.writeStringField("level", trace.run().sourceId());
        g.writeNumberField("updates", trace.updates());
        g.writeStringField("status", result.matches() ? "ok" : "diverged");
        g.writeNumberField("firstCompared", result.firstCompared());
        g.writeNumberField("resumedFrom", result.resumedFrom());
        g.writeNumberField("updatesSimulated", result.updatesSimulated());
        g.writeNumberField("statesCompared", result.statesCompared());
        g.writeFieldName("divergence");
        divergence(g, result.divergence());
        if (result.hashNote() != null) {
            g.writeStringField("hashNote", result.hashNote());
        }
    }

    /**
     * The updates a trace holds, as verify's table shows them: their number, and for a branched
     * trace (which holds the updates after its parent's) also which ones, e.g. {@code 1189 (701..1889)}.
     */
    static String updates(TraceUpdates trace) {
        long held = trace.updates() - trace.parentUpdate();
        return trace.parentUpdate() == 0 ? Long.toString(held)
                : held + " (" + trace.firstUpdate() + ".." + trace.updates() + ")";
    }

    static void divergence(JsonGenerator g, Divergence d) throws IOException {
        if (d == null) {
            g.writeNull();
            return;
        }
        g.writeStartObject();
        g.writeNumberField("update", d.update());
        g.writeStringField("body", d.body());
        g.writeStringField("field", d.field());
        g.writeStringField("expected", d.expected());
        g.writeStringField("actual", d.actual());
        g.writeEndObject();
    }

    /** One trace's test case: passed, or failed with the first divergence as its message. */
    static JUnitXml.Case junitCase(Path file, ReplayResult result, double seconds) {
        String name = file.toString();
        if (result.matches()) {
            return JUnitXml.Case.passed(name, "replay", seconds);
        }
        return new JUnitXml.Case(name, "replay", seconds, result.divergence().describe(), file + ": "
                + result.divergence().describe() + "\nreproduce: ./spacetow replay " + file + "\n", false);
    }
}
