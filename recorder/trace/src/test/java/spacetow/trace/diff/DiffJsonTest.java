package spacetow.trace.diff;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import spacetow.trace.BodyField;

/** The JSON report against its documented schema (docs/golden.md, "diff JSON"). */
class DiffJsonTest {
    static final List<String> TOP = List.of("schema", "expected", "actual", "same", "mode", "tolerance",
            "strictMetadata", "ignored", "updates", "outcomes", "timeline", "firstNumericDivergence", "bodies",
            "firstContactDifference", "firstDivergence", "counts", "groups", "metadata", "differences", "differencesOmitted", "growth", "notes");
    static final List<String> UPDATES = List.of("expected", "actual", "statesCompared", "diverged", "firstDiverged",
            "lastDiverged");
    static final List<String> VALUE = List.of("kind", "update", "time", "body", "field", "expected", "actual",
            "expectedHex", "actualHex", "error", "ulps");
    static final List<String> OTHER = VALUE.subList(0, 7);

    @BeforeAll
    static void read() throws Exception {
        TraceDiffTest.read();
    }

    static JsonNode json(DiffReport r) throws Exception {
        return new ObjectMapper().readTree(DiffJson.render(r));
    }

    static List<String> keys(JsonNode node) {
        List<String> keys = new ArrayList<>();
        for (Iterator<String> it = node.fieldNames(); it.hasNext(); ) {
            keys.add(it.next());
        }
        return keys;
    }

    @Test
    void aSameReportHasEveryDocumentedKeyAndNoDivergence() throws Exception {
        JsonNode j = json(TraceDiffTest.diff(TraceDiffTest.base, Tolerance.exact()));
        assertEquals(TOP, keys(j));
        assertEquals(DiffJson.SCHEMA, j.get("schema").asText());
        assertTrue(j.get("same").asBoolean());
        assertEquals("exact", j.get("mode").asText());
        assertTrue(j.get("tolerance").isNull());
        assertTrue(j.get("firstDivergence").isNull());
        assertEquals(UPDATES, keys(j.get("updates")));
        List<String> kinds = new ArrayList<>();
        for (Difference.Kind k : Difference.Kind.values()) {
            kinds.add(k.key());
        }
        assertEquals(kinds, keys(j.get("counts")));
        assertEquals(4, j.get("groups").size());
        assertEquals(List.of("group", "maxError", "divergentValues", "worst"), keys(j.get("groups").get(0)));
    }

    @Test
    void aDivergentReportNamesTheFirstDivergenceWithHexAndTheGrowth() throws Exception {
        DiffReport r = TraceDiffTest.diff(TraceDiffTest.states(TraceDiffTest.base, 150, TraceDiffTest.shift(BodyField.Y,
                0.25)), Tolerance.parse(List.of("position=1e-3:1e-6", "angle=0.01")));
        JsonNode j = json(r);
        assertEquals(TOP, keys(j));
        assertTrue(!j.get("same").asBoolean());
        assertEquals("tolerance", j.get("mode").asText());
        assertEquals(1e-3, j.get("tolerance").get("position").get("absolute").asDouble());
        assertEquals(1e-6, j.get("tolerance").get("position").get("relative").asDouble());
        assertEquals(0.01, j.get("tolerance").get("angle").get("absolute").asDouble());
        JsonNode first = j.get("firstDivergence");
        assertEquals(VALUE, keys(first));
        assertEquals("value", first.get("kind").asText());
        assertEquals(150, first.get("update").asLong());
        assertEquals("y", first.get("field").asText());
        assertTrue(first.get("expectedHex").asText().matches("0x[0-9a-f]{16}"));
        assertEquals(150, j.get("updates").get("firstDiverged").asLong());
        JsonNode growth = j.get("growth");
        assertTrue(growth.size() <= DiffJson.GROWTH_POINTS && growth.size() > 0);
        assertEquals(List.of("from", "to", "position", "angle", "velocity", "angularVelocity"), keys(growth.get(0)));
        assertEquals(0.0, growth.get(0).get("position").asDouble());
        assertEquals(0.25, growth.get(growth.size() - 1).get("position").asDouble(), 1e-12);
        assertTrue(j.get("groups").get(0).get("worst").get("update").asLong() >= 150);
    }

    @Test
    void otherDifferencesHaveNoHexOrError() throws Exception {
        java.util.NavigableMap<Long, List<String>> events = new java.util.TreeMap<>(TraceDiffTest.base.events());
        events.remove(events.firstKey());
        JsonNode j = json(TraceDiffTest.diff(TraceDiffTest.events(TraceDiffTest.base, events), Tolerance.exact()));
        JsonNode d = j.get("differences").get(0);
        assertEquals(OTHER, keys(d));
        assertEquals("eventMissing", d.get("kind").asText());
        assertEquals("no event", d.get("actual").asText());
        assertEquals(0, j.get("differencesOmitted").asLong());
    }
}
