package spacetow.trace.diff;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import spacetow.trace.BodyRow;

/**
 * Collects {@link BodyErrors} while {@link TraceDiff} walks the updates. Bodies are kept in id
 * order (a sorted map, so the table's order is deterministic); the first presence difference of a
 * body is the one reported.
 */
final class BodyTracker {
    private static final class Body {
        final int id;
        final String label;
        final double[] maxErrors = new double[FieldGroup.values().length];
        long firstDivergent;
        long divergentValues;
        boolean seenInExpected;
        boolean seenInActual;
        String presence = "";

        Body(int id, String label) {
            this.id = id;
            this.label = label;
        }
    }

    private final TreeMap<Integer, Body> bodies = new TreeMap<>();

    private Body body(BodyRow row) {
        return bodies.computeIfAbsent(row.id(), id -> new Body(id, row.label()));
    }

    /** The body is in both traces at this update. */
    void both(BodyRow expected) {
        Body b = body(expected);
        b.seenInExpected = true;
        b.seenInActual = true;
    }

    /** The body is only in A at update {@code k}. */
    void onlyExpected(long k, BodyRow row) {
        Body b = body(row);
        b.seenInExpected = true;
        presence(b, b.seenInActual ? "removed at update " + k + " in B" : "only in A from update " + k);
    }

    /** The body is only in B at update {@code k}. */
    void onlyActual(long k, BodyRow row) {
        Body b = body(row);
        b.seenInActual = true;
        presence(b, b.seenInExpected ? "removed at update " + k + " in A" : "only in B from update " + k);
    }

    void changed(long k, BodyRow row) {
        presence(body(row), "changed role or type at update " + k);
    }

    private static void presence(Body b, String text) {
        if (b.presence.isEmpty()) {
            b.presence = text;
        }
    }

    /** One value of the body at update {@code k}, with its error and whether it is beyond the tolerance. */
    void value(long k, BodyRow row, FieldGroup group, double error, boolean divergent) {
        Body b = body(row);
        b.maxErrors[group.ordinal()] = Math.max(b.maxErrors[group.ordinal()], error);
        if (divergent) {
            b.divergentValues++;
            if (b.firstDivergent == 0) {
                b.firstDivergent = k;
            }
        }
    }

    /** Every body seen, in id order. */
    List<BodyErrors> result() {
        List<BodyErrors> result = new ArrayList<>();
        for (Map.Entry<Integer, Body> e : bodies.entrySet()) {
            Body b = e.getValue();
            result.add(new BodyErrors(b.id, b.label, b.maxErrors, b.firstDivergent, b.divergentValues, b.presence));
        }
        return result;
    }
}
