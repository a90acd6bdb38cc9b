package spacetow.trace.diff;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.List;
import java.util.TreeSet;
import spacetow.input.InputFrame;
import spacetow.trace.BodyField;
import spacetow.trace.BodyRow;
import spacetow.trace.JsonPaths;
import spacetow.trace.KeyframeComparison;
import spacetow.trace.StateRecord;
import spacetow.trace.TraceUpdates;
import spacetow.trace.diff.Difference.Kind;

/**
 * Compares two traces update by update: the run metadata (every key of the run record except the
 * engine and format versions, which are only noted; never the environment record), the length, the inputs,
 * the body sets and every field of every body present in both, the state hash (exact mode), the
 * events and the keyframes (exact mode). Unlike a replay it does not stop at the first difference:
 * it measures how the error grows over the whole run.
 *
 * <p>Updates are compared by their absolute numbers from the first one both traces have, so a
 * trace branched from another ({@code record --from-trace}) lines up with its parent. With contacts
 * in both traces, the first contact point that differs is named ({@link ContactComparison}).
 *
 * <p>Deterministic: updates in order, bodies in the expected trace's id order, metadata keys sorted.
 */
public final class TraceDiff {
    private final TraceUpdates expected;
    private final TraceUpdates actual;
    private final Tolerance tolerance;
    private final DiffOptions options;
    private final BodyTracker bodies = new BodyTracker();
    private final double deltaT;
    private final EventComparison events;
    private final List<Difference> metadata = new ArrayList<>();
    private final List<Difference> listed = new ArrayList<>();
    private final List<String> notes = new ArrayList<>();
    private final long[] counts = new long[Kind.values().length];
    private final double[] maxError = new double[FieldGroup.values().length];
    private final Difference[] worst = new Difference[FieldGroup.values().length];
    private final long[] divergentValues = new long[FieldGroup.values().length];
    /** Bodies whose presence or identity currently differs: reported when that starts, not every update. */
    private final TreeSet<Integer> bodyMismatch = new TreeSet<>();
    private final ErrorSeries errors = new ErrorSeries();
    private final RunOutcome.Walk expectedOutcome;
    private final RunOutcome.Walk actualOutcome;
    private final EventTimeline.Side expectedEvents;
    private final EventTimeline.Side actualEvents;
    private Difference first;
    private Difference firstValue;
    private Difference firstContact;
    private long divergentUpdates;
    private long firstDivergent;
    private long lastDivergent;

    private TraceDiff(TraceUpdates expected, TraceUpdates actual, DiffOptions options) {
        this.expected = expected;
        this.actual = actual;
        this.options = options;
        this.tolerance = options.tolerance();
        this.deltaT = expected.run().config().deltaT();
        this.events = new EventComparison(tolerance);
        long first = Math.max(expected.firstUpdate(), actual.firstUpdate());
        this.expectedOutcome = new RunOutcome.Walk(deltaT);
        this.actualOutcome = new RunOutcome.Walk(actual.run().config().deltaT());
        this.expectedEvents = new EventTimeline.Side(first);
        this.actualEvents = new EventTimeline.Side(first);
    }

    /**
     * Compares {@code actual} against {@code expected} with strict metadata (as goldens are
     * compared); the names are for the report.
     */
    public static DiffReport compare(TraceUpdates expected, TraceUpdates actual, Tolerance tolerance,
            String expectedName, String actualName) {
        return compare(expected, actual, new DiffOptions(tolerance, true, java.util.Set.of()), expectedName, actualName);
    }

    /**
     * Compares {@code actual} against {@code expected}; the names are for the report. Both are
     * walked side by side, each update let go of once compared, so two {@link spacetow.trace.TraceStream}s
     * are compared in the memory of their windows and of what the report keeps.
     */
    public static DiffReport compare(TraceUpdates expected, TraceUpdates actual, DiffOptions options,
            String expectedName, String actualName) {
        TraceDiff diff = new TraceDiff(expected, actual, options);
        long compared = diff.run();
        List<DiffReport.GroupSummary> groups = new ArrayList<>();
        for (FieldGroup g : FieldGroup.values()) {
            groups.add(new DiffReport.GroupSummary(g, diff.maxError[g.ordinal()], diff.worst[g.ordinal()],
                    diff.divergentValues[g.ordinal()]));
        }
        Difference first = diff.first != null ? diff.first : diff.metadata.isEmpty() ? null : diff.metadata.get(0);
        DiffReport.Story story = new DiffReport.Story(diff.expectedOutcome.outcome(expected.updates()),
                diff.actualOutcome.outcome(actual.updates()), EventTimeline.align(diff.expectedEvents, diff.actualEvents),
                diff.firstValue, diff.bodies.result(), diff.firstContact);
        return new DiffReport(expectedName, actualName, options, diff.deltaT, expected.updates(), actual.updates(),
                compared, first, List.copyOf(diff.metadata), List.copyOf(diff.listed), diff.counts, List.copyOf(groups),
                diff.divergentUpdates, diff.firstDivergent, diff.lastDivergent, List.copyOf(diff.notes),
                diff.errors.upTo(Math.min(expected.updates(), actual.updates())), story);
    }

    /**
     * Every stage in update order, both traces walked to their ends (each run's story takes all
     * its events); returns the number of states compared.
     */
    private long run() {
        compareMetadata();
        // A branched trace starts after its parent's update: updates line up by their absolute numbers.
        long firstCompared = Math.max(expected.firstUpdate(), actual.firstUpdate());
        long compared = 0;
        for (long k = 0; ; k++) {
            boolean inExpected = expected.has(k);
            boolean inActual = actual.has(k);
            if (!inExpected && !inActual) {
                break;
            }
            if (inExpected) {
                tell(expectedOutcome, expectedEvents, k, expected.events(k));
            }
            if (inActual) {
                tell(actualOutcome, actualEvents, k, actual.events(k));
            }
            if (inExpected && inActual && k >= firstCompared) {
                compared += compareUpdate(k);
            }
            // A trace that has ended keeps what it holds past its last state for its story (tellRest).
            if (inExpected) {
                expected.release(k);
            }
            if (inActual) {
                actual.release(k);
            }
        }
        tellRest(expected, expectedOutcome, expectedEvents);
        tellRest(actual, actualOutcome, actualEvents);
        long common = Math.min(expected.updates(), actual.updates());
        if (expected.updates() != actual.updates()) {
            add(Difference.of(Kind.LENGTH, common + 1, (common + 1) * deltaT, "", "updates",
                    expected.updates() + " updates", actual.updates() + " updates"));
        }
        return compared;
    }

    /** One update both traces have; returns 1 when its states were compared, else 0. */
    private int compareUpdate(long k) {
        compareInput(k);
        StateRecord e = expected.state(k);
        StateRecord a = actual.state(k);
        if (e != null && a != null) {
            compareState(k, e, a);
        }
        if (tolerance.isExact() && firstContact == null && expected.hasContacts() && actual.hasContacts()) {
            firstContact = ContactComparison.compare(k, k * deltaT, expected.contacts(k), actual.contacts(k));
            if (firstContact != null) {
                add(firstContact);
            }
        }
        for (Difference d : events.compare(k, k * deltaT, expected.events(k), actual.events(k))) {
            add(d);
        }
        if (tolerance.isExact()) {
            compareKeyframe(k);
        }
        return e != null && a != null ? 1 : 0;
    }

    /** The events of update {@code k} of one trace, told to its outcome and its side of the timeline. */
    private static void tell(RunOutcome.Walk outcome, EventTimeline.Side timeline, long k, List<String> events) {
        outcome.events(k, events);
        timeline.events(k, events);
    }

    /** The events a trace cut short holds past its last state: part of its story, not of its updates. */
    private static void tellRest(TraceUpdates trace, RunOutcome.Walk outcome, EventTimeline.Side timeline) {
        for (long k = trace.updates() + 1; k <= trace.lastHeld(); k++) {
            tell(outcome, timeline, k, trace.events(k));
        }
    }

    private void compareMetadata() {
        MetadataComparison comparison = MetadataComparison.of(expected.runMetadata(), actual.runMetadata(), options);
        metadata.addAll(comparison.differences());
        notes.addAll(comparison.notes());
        counts[Kind.METADATA.ordinal()] += comparison.differences().size();
    }

    private void compareInput(long k) {
        InputFrame e = expected.input(k);
        InputFrame a = actual.input(k);
        if (e == null || a == null) {
            return;
        }
        if (e.bits() != a.bits()) {
            add(Difference.of(Kind.INPUT, k, k * deltaT, "", "bits", e.toString(), a.toString()));
        }
    }

    private void compareState(long k, StateRecord e, StateRecord a) {
        boolean valuesDiffer = false;
        for (BodyRow row : e.bodies()) {
            BodyRow other = a.body(row.id());
            if (other == null) {
                bodies.onlyExpected(k, row);
                bodyStarts(k, Kind.BODY_DISAPPEARED, row, "present", "absent");
                continue;
            }
            if (!row.role().equals(other.role()) || !row.type().equals(other.type())) {
                bodies.changed(k, row);
                bodyStarts(k, Kind.BODY_CHANGED, row, row.role() + " " + row.type(), other.role() + " " + other.type());
                continue;
            }
            bodies.both(row);
            bodyMismatch.remove(row.id());
            valuesDiffer |= compareValues(k, row, other);
        }
        for (BodyRow other : a.bodies()) {
            if (e.body(other.id()) == null) {
                bodies.onlyActual(k, other);
                bodyStarts(k, Kind.BODY_APPEARED, other, "absent", "present");
            }
        }
        if (tolerance.isExact() && !valuesDiffer && sameHashDefinition() && e.hash() != a.hash() && counts(k)) {
            add(Difference.of(Kind.HASH, k, k * deltaT, "", "hash", "0x" + spacetow.trace.DoubleBits.hex64(e.hash()),
                    "0x" + spacetow.trace.DoubleBits.hex64(a.hash())));
        }
    }

    /** Whether both traces' hashes are of one state-hash definition, so that they compare. */
    private boolean sameHashDefinition() {
        return expected.hashDefinition() == actual.hashDefinition();
    }

    /** Whether update {@code k} has no body set difference yet (a hash difference would only repeat it). */
    private boolean counts(long k) {
        return lastDivergent != k;
    }

    private void bodyStarts(long k, Kind kind, BodyRow row, String e, String a) {
        if (bodyMismatch.add(row.id())) {
            add(Difference.of(kind, k, k * deltaT, row.label(), "body", e, a));
        } else {
            markUpdate(k);
        }
    }

    /** Every field of one body; returns whether any is beyond the tolerance. */
    private boolean compareValues(long k, BodyRow e, BodyRow a) {
        boolean differ = false;
        for (BodyField field : BodyField.values()) {
            FieldGroup group = FieldGroup.of(field);
            double ev = e.value(field);
            double av = a.value(field);
            double error = Tolerance.error(ev, av);
            int g = group.ordinal();
            errors.max(g, k, error);
            boolean matches = tolerance.matches(group, ev, av);
            bodies.value(k, e, group, error, !matches);
            if (matches) {
                maxError[g] = Math.max(maxError[g], error);
                continue;
            }
            differ = true;
            Difference d = new Difference(Kind.VALUE, k, k * deltaT, e.label(), field.key(), Numbers.decimal(ev),
                    Numbers.decimal(av), Numbers.hex(ev), Numbers.hex(av), error);
            divergentValues[g]++;
            if (worst[g] == null || error > worst[g].error()) {
                worst[g] = d;
            }
            maxError[g] = Math.max(maxError[g], error);
            if (firstValue == null) {
                firstValue = d;
            }
            add(d);
        }
        return differ;
    }

    private void compareKeyframe(long k) {
        JsonNode e = expected.keyframe(k);
        JsonNode a = actual.keyframe(k);
        if (e == null || a == null) {
            return;
        }
        String path = KeyframeComparison.firstDifference("keyframe", e, a, sameHashDefinition());
        if (path != null) {
            add(Difference.of(Kind.KEYFRAME, k, k * deltaT, "", path, JsonPaths.leaf(e, path), JsonPaths.leaf(a, path)));
        }
    }

    private void add(Difference d) {
        counts[d.kind().ordinal()]++;
        markUpdate(d.update());
        if (first == null) {
            first = d;
        }
        if (d.kind() != Kind.VALUE && listed.size() < DiffReport.LISTED) {
            listed.add(d);
        }
    }

    private void markUpdate(long k) {
        if (lastDivergent != k) {
            divergentUpdates++;
            lastDivergent = k;
            if (firstDivergent == 0) {
                firstDivergent = k;
            }
        }
    }
}
