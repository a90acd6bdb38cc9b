package spacetow.trace.diff;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.NavigableMap;
import java.util.TreeMap;
import java.util.function.UnaryOperator;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import spacetow.golden.GoldenFixtures;
import spacetow.trace.BodyField;
import spacetow.trace.BodyRow;
import spacetow.trace.StateRecord;
import spacetow.trace.Trace;
import spacetow.trace.TraceReader;
import spacetow.trace.diff.Difference.Kind;

/**
 * The diff on a real trace (the level 1 crash golden: a ship, a payload, debris appearing, events)
 * against copies of it changed in one known way each.
 */
class TraceDiffTest {
    static Trace base;

    @BeforeAll
    static void read() throws IOException {
        base = TraceReader.read(GoldenFixtures.repo().goldenDir().resolve("level1-crash.mcap"));
    }

    /** {@code trace} with every state from update {@code from} on passed through {@code change}. */
    static Trace states(Trace trace, long from, UnaryOperator<StateRecord> change) {
        NavigableMap<Long, StateRecord> states = new TreeMap<>(trace.states());
        for (Map.Entry<Long, StateRecord> e : trace.states().tailMap(from, true).entrySet()) {
            states.put(e.getKey(), change.apply(e.getValue()));
        }
        return new Trace(trace.run(), trace.runMetadata(), trace.environment(), trace.inputs(), states, trace.events(),
                trace.keyframes(), trace.updates(), trace.stateEvery(), trace.keyframeEvery());
    }

    /** Every body's {@code field} moved by {@code delta}. */
    static UnaryOperator<StateRecord> shift(BodyField field, double delta) {
        return s -> {
            List<BodyRow> rows = new ArrayList<>();
            for (BodyRow r : s.bodies()) {
                double[] v = new double[BodyField.values().length];
                for (BodyField f : BodyField.values()) {
                    v[f.ordinal()] = r.value(f) + (f == field ? delta : 0.0);
                }
                rows.add(new BodyRow(r.id(), r.role(), r.type(), v));
            }
            return new StateRecord(s.update(), s.hash(), rows);
        };
    }

    static Trace events(Trace trace, NavigableMap<Long, List<String>> events) {
        return new Trace(trace.run(), trace.runMetadata(), trace.environment(), trace.inputs(), trace.states(), events,
                trace.keyframes(), trace.updates(), trace.stateEvery(), trace.keyframeEvery());
    }

    static DiffReport diff(Trace actual, Tolerance tolerance) {
        return TraceDiff.compare(base, actual, tolerance, "a", "b");
    }

    @Test
    void aTraceIsTheSameAsItself() {
        DiffReport r = diff(base, Tolerance.exact());
        assertTrue(r.same());
        assertEquals(0, r.total());
        assertEquals(base.updates(), r.comparedStates());
        assertTrue(DiffText.render(r).startsWith("same (exact mode): a and b, " + base.updates() + " states compared"));
    }

    @Test
    void aPerturbationWithinTheToleranceIsTheSameInToleranceModeButNotInExactMode() {
        Trace nudged = states(base, 100, shift(BodyField.X, 1e-9));
        assertTrue(diff(nudged, Tolerance.parse(List.of("position=1e-8"))).same());
        DiffReport exact = diff(nudged, Tolerance.exact());
        assertFalse(exact.same());
        Difference first = exact.first();
        assertEquals(Kind.VALUE, first.kind());
        assertEquals(100, first.update());
        assertEquals(100 * base.run().config().deltaT(), first.time());
        assertEquals("x", first.field());
        BodyRow ship = base.states().get(100L).bodies().get(0);
        assertEquals(ship.label(), first.body());
        assertEquals("0x" + spacetow.trace.DoubleBits.hex(ship.value(BodyField.X)), first.expectedHex());
        assertEquals(100, exact.firstDivergentUpdate());
        assertEquals(base.updates(), exact.lastDivergentUpdate());
        assertEquals(base.updates() - 99, exact.divergentUpdates());
    }

    @Test
    void aPerturbationBeyondTheToleranceDiffersAndIsMeasuredInItsGroupOnly() {
        Trace nudged = states(base, 200, shift(BodyField.VY, 1e-3));
        DiffReport r = diff(nudged, Tolerance.parse(List.of("1e-6")));
        assertFalse(r.same());
        assertEquals(200, r.first().update());
        assertEquals("vy", r.first().field());
        DiffReport.GroupSummary velocity = r.groups().get(FieldGroup.VELOCITY.ordinal());
        // Adding 1e-3 to a value of order 1 rounds the sum by at most half an ulp of it (~1e-16).
        assertEquals(1e-3, velocity.maxError(), 1e-12);
        assertTrue(velocity.divergentValues() > 0);
        assertEquals(0.0, r.groups().get(FieldGroup.POSITION.ordinal()).maxError());
        assertEquals(0, r.groups().get(FieldGroup.ANGLE.ordinal()).divergentValues());
        // The growth curve: nothing before update 200, the perturbation after it.
        for (DiffReport.Bucket b : r.growth(10)) {
            if (b.to() < 200) {
                assertEquals(0.0, b.maxError(), b.from() + ".." + b.to());
            } else if (b.from() >= 200) {
                assertEquals(1e-3, b.maxError(), 1e-12, b.from() + ".." + b.to());
            }
        }
    }

    @Test
    void theToleranceRuleIsAbsolutePlusRelative() {
        Tolerance t = Tolerance.parse(List.of("position=1e-6:1e-3"));
        assertTrue(t.matches(FieldGroup.POSITION, 1000.0, 1000.0 + 1.0));
        assertFalse(t.matches(FieldGroup.POSITION, 1000.0, 1000.0 + 1.01));
        assertTrue(t.matches(FieldGroup.POSITION, 0.0, 1e-6));
        assertFalse(t.matches(FieldGroup.ANGLE, 0.0, 1e-6), "groups not named are exact up to the value");
        assertTrue(t.matches(FieldGroup.ANGLE, 0.0, -0.0));
        assertFalse(Tolerance.exact().matches(FieldGroup.ANGLE, 0.0, -0.0));
        assertFalse(t.matches(FieldGroup.POSITION, Double.NaN, 0.0));
        assertTrue(t.matches(FieldGroup.POSITION, Double.NaN, Double.NaN));
        assertEquals(Double.POSITIVE_INFINITY, Tolerance.error(Double.NaN, 1.0));
    }

    @Test
    void aBodyThatDisappearsIsReportedOnceWhereItStarts() {
        List<BodyRow> at400 = base.states().get(400L).bodies();
        BodyRow gone = at400.get(at400.size() - 1);
        Trace without = states(base, 400, s -> {
            List<BodyRow> rows = new ArrayList<>(s.bodies());
            rows.removeIf(b -> b.id() == gone.id());
            return new StateRecord(s.update(), s.hash(), rows);
        });
        DiffReport r = diff(without, Tolerance.exact());
        assertEquals(1, r.count(Kind.BODY_DISAPPEARED));
        assertEquals(0, r.count(Kind.BODY_APPEARED));
        assertEquals(Kind.BODY_DISAPPEARED, r.first().kind());
        assertEquals(400, r.first().update());
        assertEquals(gone.label(), r.first().body());
        assertEquals(base.updates() - 399, r.divergentUpdates());
        DiffReport back = TraceDiff.compare(without, base, Tolerance.exact(), "b", "a");
        assertEquals(1, back.count(Kind.BODY_APPEARED));
    }

    @Test
    void eventsMissingExtraAndChangedAreTold() {
        NavigableMap<Long, List<String>> events = new TreeMap<>(base.events());
        Map.Entry<Long, List<String>> firstEvents = events.firstEntry();
        events.remove(firstEvents.getKey());
        String changed = firstEvents.getValue().get(0).replace("\"update\"", "\"note\":1,\"update\"");
        List<String> next = new ArrayList<>(events.getOrDefault(firstEvents.getKey() + 1, List.of()));
        next.add(changed);
        events.put(firstEvents.getKey() + 1, next);
        DiffReport r = diff(events(base, events), Tolerance.exact());
        assertEquals(firstEvents.getValue().size(), r.count(Kind.EVENT_MISSING));
        assertEquals(1, r.count(Kind.EVENT_EXTRA));
        assertEquals(firstEvents.getKey(), r.first().update());
        assertEquals(Kind.EVENT_MISSING, r.first().kind());
        NavigableMap<Long, List<String>> edited = new TreeMap<>(base.events());
        edited.put(firstEvents.getKey(), List.of(changed));
        DiffReport c = diff(events(base, edited), Tolerance.exact());
        assertEquals(1, c.count(Kind.EVENT_CHANGED));
        assertEquals(firstEvents.getValue().size() - 1, c.count(Kind.EVENT_MISSING));
    }

    @Test
    void runMetadataCountsButTheEngineVersionAndTheEnvironmentDoNot() {
        Map<String, String> run = new TreeMap<>(base.runMetadata());
        run.put("engine_version", "crappy 9.9");
        Map<String, String> environment = new TreeMap<>(base.environment());
        environment.put("java_version", "25");
        Trace other = new Trace(base.run(), run, environment, base.inputs(), base.states(), base.events(),
                base.keyframes(), base.updates(), base.stateEvery(), base.keyframeEvery());
        DiffReport r = diff(other, Tolerance.exact());
        assertTrue(r.same());
        assertEquals(1, r.notes().size());
        run.put("seed", "7");
        r = diff(other, Tolerance.exact());
        assertFalse(r.same());
        assertEquals("seed", r.metadata().get(0).field());
        assertEquals(Kind.METADATA, r.first().kind());
        run.remove("seed");
        run.put("seed", base.runMetadata().get("seed"));
        run.put("world_config", base.runMetadata().get("world_config").replace("\"iterations\":100", "\"iterations\":25"));
        r = diff(other, Tolerance.exact());
        assertEquals(1, r.metadata().size(), r.metadata().toString());
        assertEquals("world_config.iterations", r.metadata().get(0).field());
        assertEquals("100", r.metadata().get(0).expected());
        assertEquals("25", r.metadata().get(0).actual());
        assertTrue(DiffText.render(r).contains("metadata world_config.iterations: expected 100, actual 25"),
                DiffText.render(r));
    }

    @Test
    void aShorterTraceDiffersInLength() {
        NavigableMap<Long, StateRecord> states = new TreeMap<>(base.states().headMap(300L, true));
        Trace shorter = new Trace(base.run(), base.runMetadata(), base.environment(), base.inputs().subList(0, 300),
                states, new TreeMap<>(base.events().headMap(300L, true)), new TreeMap<>(base.keyframes().headMap(300L, true)),
                300, base.stateEvery(), base.keyframeEvery());
        DiffReport r = diff(shorter, Tolerance.exact());
        assertEquals(1, r.count(Kind.LENGTH));
        assertEquals(301, r.first().update());
        assertEquals(300, r.comparedStates());
        assertNull(r.groups().get(0).worst());
    }

    @Test
    void theTextStaysShortForAHugeDiff() {
        Trace everywhere = states(base, 1, shift(BodyField.ANGLE, 0.5));
        NavigableMap<Long, List<String>> events = new TreeMap<>();
        for (long k = 1; k <= base.updates(); k++) {
            events.put(k, List.of("{\"update\":" + k + ",\"kind\":\"noise\"}"));
        }
        DiffReport r = diff(events(everywhere, events), Tolerance.exact());
        String text = DiffText.render(r);
        assertTrue(r.total() > 1000);
        assertTrue(text.lines().count() < DiffText.MAX_LINES, text);
        assertTrue(text.contains("other differences (" + DiffText.SHOWN + " of "), text);
        assertTrue(r.listed().size() <= DiffReport.LISTED);
    }
}
