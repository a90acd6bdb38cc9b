package spacetow.trace.diff;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.NavigableMap;
import java.util.Set;
import java.util.TreeMap;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import spacetow.golden.GoldenFixtures;
import spacetow.trace.BodyRow;
import spacetow.trace.StateRecord;
import spacetow.trace.Trace;
import spacetow.trace.TraceReader;

/**
 * The story part of the diff on real goldens: outcomes read from their events, the event
 * timeline aligned across a shift, bodies removed from one trace, metadata strictness, and the
 * ulp distance in closed form.
 */
class StoryTest {
    static Trace crash;

    @BeforeAll
    static void read() throws IOException {
        TraceDiffTest.read();
        crash = TraceDiffTest.base;
    }

    private static Trace golden(String name) throws IOException {
        return TraceReader.read(GoldenFixtures.repo().goldenDir().resolve(name + ".mcap"));
    }

    @Test
    void outcomesAreReadFromTheEvents() throws IOException {
        RunOutcome complete = RunOutcome.of(golden("level1-complete"));
        assertEquals(RunOutcome.Status.COMPLETED, complete.status());
        assertTrue(complete.detail().startsWith("level1"), complete.detail());
        assertTrue(complete.fuelUsed() > 0.0);
        RunOutcome crashed = RunOutcome.of(crash);
        assertEquals(RunOutcome.Status.RUNNING, crashed.status(), "the crash script respawns after the crash");
        assertEquals(crash.updates(), crashed.update());
        assertEquals(1, crashed.crashes());
        assertEquals(1, crashed.respawns());
        RunOutcome lost = RunOutcome.of(golden("level1-lose"));
        assertEquals(2, lost.crashes(), "payload and ship");
    }

    @Test
    void aRunCutBeforeItsRespawnEndsCrashed() {
        long respawn = firstUpdateOf(crash, "respawn");
        RunOutcome cut = RunOutcome.of(cut(crash, respawn - 1));
        assertEquals(RunOutcome.Status.CRASHED, cut.status());
        assertEquals(firstUpdateOf(crash, "crash"), cut.update());
        assertTrue(cut.detail().startsWith("ship hit "), cut.detail());
    }

    @Test
    void eventsThatHappenLaterAlignAsShiftedNotAsMissingAndExtra() {
        NavigableMap<Long, List<String>> shifted = new TreeMap<>();
        for (Map.Entry<Long, List<String>> e : crash.events().entrySet()) {
            shifted.put(e.getKey() + 5, e.getValue());
        }
        DiffReport r = TraceDiffTest.diff(TraceDiffTest.events(crash, shifted), Tolerance.exact());
        EventTimeline t = r.story().timeline();
        assertEquals(0, t.onlyExpected());
        assertEquals(0, t.onlyActual());
        assertTrue(t.matched() > 0);
        for (EventTimeline.Entry e : t.entries()) {
            assertEquals(5, e.shift(), e.toString());
        }
        assertTrue(DiffText.render(r).contains("+5"), DiffText.render(r));
    }

    @Test
    void anEventOnlyOneRunHasIsListedOnItsSide() {
        NavigableMap<Long, List<String>> without = new TreeMap<>(crash.events());
        long respawn = firstUpdateOf(crash, "respawn");
        without.remove(respawn);
        EventTimeline t = TraceDiffTest.diff(TraceDiffTest.events(crash, without), Tolerance.exact()).story().timeline();
        assertEquals(1, t.onlyExpected());
        assertEquals(0, t.onlyActual());
        assertTrue(t.entries().stream().anyMatch(e -> e.identity().equals("respawn") && e.side().equals("onlyExpected")));
    }

    @Test
    void aBodyRemovedFromBIsReportedAsRemovedNotAsZeroError() {
        int ship = crash.states().get(300L).bodies().get(0).id();
        Trace removed = TraceDiffTest.states(crash, 300, s -> {
            List<BodyRow> rows = new ArrayList<>(s.bodies());
            rows.removeIf(row -> row.id() == ship);
            return new StateRecord(s.update(), s.hash(), rows);
        });
        DiffReport r = TraceDiffTest.diff(removed, Tolerance.exact());
        BodyErrors body = r.story().bodies().stream().filter(b -> b.id() == ship).findFirst().orElseThrow();
        assertEquals("removed at update 300 in B", body.presence());
        assertTrue(body.differs());
        assertTrue(DiffText.render(r).contains("removed at update 300 in B"), DiffText.render(r));
    }

    @Test
    void metadataDiffersOnlyWhenStrictAndIgnoredFieldsAreLeftOut() {
        Map<String, String> run = new HashMap<>(crash.runMetadata());
        run.put("seed", "0");
        Trace other = new Trace(crash.run(), run, crash.environment(), crash.inputs(), crash.states(), crash.events(),
                crash.keyframes(), crash.updates(), crash.stateEvery(), crash.keyframeEvery());
        DiffReport lenient = TraceDiff.compare(crash, other, DiffOptions.of(Tolerance.exact(), false, null), "a", "b");
        assertTrue(lenient.same());
        assertTrue(lenient.onlyMetadataDiffers());
        assertTrue(DiffText.render(lenient).contains("metadata seed: expected 1, actual 0"), DiffText.render(lenient));
        DiffReport strict = TraceDiff.compare(crash, other, DiffOptions.of(Tolerance.exact(), true, null), "a", "b");
        assertFalse(strict.same());
        DiffReport ignored = TraceDiff.compare(crash, other, DiffOptions.of(Tolerance.exact(), true, List.of("seed")), "a",
                "b");
        assertTrue(ignored.same());
        assertTrue(ignored.metadata().isEmpty());
        assertEquals(Set.of("seed"), ignored.options().ignore());
    }

    @Test
    void ulpsCountTheDoublesInBetween() {
        assertEquals(0, Numbers.ulps(1.0, 1.0));
        assertEquals(1, Numbers.ulps(1.0, Math.nextUp(1.0)));
        assertEquals(1, Numbers.ulps(0.0, -0.0));
        assertEquals(3, Numbers.ulps(Double.MIN_VALUE, -Double.MIN_VALUE), "min to +0 to -0 to -min");
        // 1.0 and 2.0 differ by one in the exponent field: 2^52 doubles apart.
        assertEquals(1L << 52, Numbers.ulps(1.0, 2.0));
        assertEquals(-1, Numbers.ulps(Double.NaN, 1.0));
        assertEquals(Long.MAX_VALUE, Numbers.ulps(-Double.MAX_VALUE, Double.MAX_VALUE));
    }

    @Test
    void theFirstNumericDivergenceCarriesItsUlps() {
        DiffReport r = TraceDiffTest.diff(TraceDiffTest.states(crash, 100, s -> {
            List<BodyRow> rows = new ArrayList<>();
            for (BodyRow row : s.bodies()) {
                double[] v = row.values().clone();
                v[0] = Math.nextUp(v[0]);
                rows.add(new BodyRow(row.id(), row.role(), row.type(), v));
            }
            return new StateRecord(s.update(), s.hash(), rows);
        }), Tolerance.exact());
        Difference first = r.story().firstValue();
        assertEquals(100, first.update());
        assertEquals(1, first.ulps());
        assertTrue(DiffText.render(r).contains("(1 ulp)"), DiffText.render(r));
    }

    private static long firstUpdateOf(Trace trace, String kind) {
        for (Map.Entry<Long, List<String>> e : trace.events().entrySet()) {
            for (String event : e.getValue()) {
                if (event.contains("\"kind\":\"" + kind + "\"")) {
                    return e.getKey();
                }
            }
        }
        throw new AssertionError("no " + kind + " event");
    }

    private static Trace cut(Trace trace, long last) {
        return new Trace(trace.run(), trace.runMetadata(), trace.environment(), trace.inputs().subList(0, (int) last),
                new TreeMap<>(trace.states().headMap(last, true)), new TreeMap<>(trace.events().headMap(last, true)),
                new TreeMap<>(trace.keyframes().headMap(last, true)), last, trace.stateEvery(), trace.keyframeEvery());
    }
}
