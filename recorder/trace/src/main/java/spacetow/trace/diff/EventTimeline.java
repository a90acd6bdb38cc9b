package spacetow.trace.diff;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import spacetow.trace.Trace;

/**
 * The two runs' events aligned as stories: a longest common subsequence over each event's
 * identity (its kind and its text fields, such as {@code crash what=ship hit=walls}), so an event
 * that happens later in B pairs with its twin in A and reads as "shifted by N updates" instead of
 * one missing and one extra event. {@code fuel_used} (one per thrusting update) is left out; the
 * outcomes carry the fuel. Deterministic: ties in the alignment prefer pairing the earliest events.
 *
 * @param entries the aligned events in story order
 */
public record EventTimeline(List<Entry> entries) {
    /** Events beyond this many per trace are not aligned (the alignment is quadratic); they are counted. */
    static final int MAX_EVENTS = 2000;
    static final String LEFT_OUT = "fuel_used";

    /**
     * One event of the story.
     *
     * @param identity "crash what=ship hit=walls"
     * @param expectedUpdate its update in A, or 0 when only B has it
     * @param actualUpdate its update in B, or 0 when only A has it
     * @param sameJson both sides carry exactly the same event (same update and values)
     */
    public record Entry(String identity, long expectedUpdate, long actualUpdate, boolean sameJson) {
        public boolean matched() {
            return expectedUpdate > 0 && actualUpdate > 0;
        }

        /** Updates B's event comes after A's (negative: before). */
        public long shift() {
            return actualUpdate - expectedUpdate;
        }

        /** "matched", "onlyExpected" or "onlyActual". */
        public String side() {
            return matched() ? "matched" : expectedUpdate > 0 ? "onlyExpected" : "onlyActual";
        }
    }

    private record Event(long update, String identity, String json) {
    }

    /**
     * The events of both traces from the first update both hold (a trace branched from the other
     * has none of the updates before its branch point), aligned.
     */
    public static EventTimeline align(Trace expected, Trace actual) {
        long first = Math.max(expected.firstUpdate(), actual.firstUpdate());
        return align(Side.of(expected, first), Side.of(actual, first));
    }

    /**
     * One trace's events as the alignment takes them, told update by update in update order:
     * those from the first update both traces hold, less {@code fuel_used}, at most
     * {@link #MAX_EVENTS}.
     */
    static final class Side {
        private final long first;
        private final List<Event> events = new ArrayList<>();

        Side(long first) {
            this.first = first;
        }

        static Side of(Trace trace, long first) {
            Side side = new Side(first);
            for (Map.Entry<Long, List<String>> e : trace.events().tailMap(first, true).entrySet()) {
                side.events(e.getKey(), e.getValue());
            }
            return side;
        }

        /** The events of update {@code update}, as their JSON text. */
        void events(long update, List<String> texts) {
            if (update < first) {
                return;
            }
            for (String json : texts) {
                JsonNode event = RunOutcome.parse(json);
                String kind = event.path("kind").asText();
                if (!kind.equals(LEFT_OUT) && events.size() < MAX_EVENTS) {
                    events.add(new Event(update, identity(kind, event), json));
                }
            }
        }
    }

    /** Both sides' events aligned. */
    static EventTimeline align(Side expected, Side actual) {
        List<Event> a = expected.events;
        List<Event> b = actual.events;
        int n = a.size();
        int m = b.size();
        int[][] lcs = new int[n + 1][m + 1];
        for (int i = n - 1; i >= 0; i--) {
            for (int j = m - 1; j >= 0; j--) {
                lcs[i][j] = a.get(i).identity().equals(b.get(j).identity()) ? lcs[i + 1][j + 1] + 1
                        : Math.max(lcs[i + 1][j], lcs[i][j + 1]);
            }
        }
        List<Entry> entries = new ArrayList<>();
        int i = 0;
        int j = 0;
        while (i < n || j < m) {
            if (i < n && j < m && a.get(i).identity().equals(b.get(j).identity()) && lcs[i][j] == lcs[i + 1][j + 1] + 1) {
                entries.add(new Entry(a.get(i).identity(), a.get(i).update(), b.get(j).update(),
                        a.get(i).update() == b.get(j).update() && a.get(i).json().equals(b.get(j).json())));
                i++;
                j++;
            } else if (skipExpected(a, b, lcs, i, j)) {
                entries.add(new Entry(a.get(i).identity(), a.get(i).update(), 0, false));
                i++;
            } else {
                entries.add(new Entry(b.get(j).identity(), 0, b.get(j).update(), false));
                j++;
            }
        }
        return new EventTimeline(List.copyOf(entries));
    }

    /** Whether to pass over A's event next: the longer alignment, or on a tie the earlier event. */
    private static boolean skipExpected(List<Event> a, List<Event> b, int[][] lcs, int i, int j) {
        if (i >= a.size() || j >= b.size()) {
            return j >= b.size();
        }
        if (lcs[i + 1][j] != lcs[i][j + 1]) {
            return lcs[i + 1][j] > lcs[i][j + 1];
        }
        return a.get(i).update() <= b.get(j).update();
    }

    public long matched() {
        return entries.stream().filter(Entry::matched).count();
    }

    /** Matched events at the same update with the same values. */
    public long identical() {
        return entries.stream().filter(e -> e.matched() && e.sameJson()).count();
    }

    public long onlyExpected() {
        return entries.stream().filter(e -> e.actualUpdate() == 0).count();
    }

    public long onlyActual() {
        return entries.stream().filter(e -> e.expectedUpdate() == 0).count();
    }

    /** Whether both stories are the same event for event. */
    public boolean same() {
        return identical() == entries.size();
    }

    /** The kind and every text field but the kind: what the event is, not where or how much. */
    static String identity(String kind, JsonNode event) {
        StringBuilder sb = new StringBuilder(kind);
        for (Iterator<Map.Entry<String, JsonNode>> it = event.fields(); it.hasNext(); ) {
            Map.Entry<String, JsonNode> f = it.next();
            if (f.getValue().isTextual() && !f.getKey().equals("kind") && !f.getKey().endsWith("Bits")) {
                sb.append(' ').append(f.getKey()).append('=').append(f.getValue().asText());
            }
        }
        return sb.toString();
    }
}
