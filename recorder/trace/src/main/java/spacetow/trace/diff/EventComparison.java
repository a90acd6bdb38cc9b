package spacetow.trace.diff;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import spacetow.trace.diff.Difference.Kind;

/**
 * The events of one update, expected against actual. Exact mode: the same JSON text (the writer
 * is deterministic, and doubles carry their bits). Tolerance mode: the same fields with every
 * double within the position tolerance (event doubles are points and distances) and the
 * {@code *Bits} twins ignored. Matching events pair first; of the rest, events of the same kind
 * pair as changed, in order, and what is left is missing or extra.
 */
final class EventComparison {
    private static final ObjectMapper MAPPER = new ObjectMapper();

    private final Tolerance tolerance;

    EventComparison(Tolerance tolerance) {
        this.tolerance = tolerance;
    }

    List<Difference> compare(long update, double time, List<String> expected, List<String> actual) {
        if (expected.equals(actual)) {
            return List.of();
        }
        boolean[] usedE = new boolean[expected.size()];
        boolean[] usedA = new boolean[actual.size()];
        for (int i = 0; i < expected.size(); i++) {
            for (int j = 0; j < actual.size(); j++) {
                if (!usedA[j] && same(expected.get(i), actual.get(j))) {
                    usedE[i] = true;
                    usedA[j] = true;
                    break;
                }
            }
        }
        List<Difference> result = new ArrayList<>();
        for (int i = 0; i < expected.size(); i++) {
            if (usedE[i]) {
                continue;
            }
            String kind = kind(expected.get(i));
            int j = 0;
            while (j < actual.size() && (usedA[j] || !kind(actual.get(j)).equals(kind))) {
                j++;
            }
            if (j < actual.size()) {
                usedA[j] = true;
                result.add(Difference.of(Kind.EVENT_CHANGED, update, time, "", kind, expected.get(i), actual.get(j)));
            } else {
                result.add(Difference.of(Kind.EVENT_MISSING, update, time, "", kind, expected.get(i), "no event"));
            }
        }
        for (int j = 0; j < actual.size(); j++) {
            if (!usedA[j]) {
                result.add(Difference.of(Kind.EVENT_EXTRA, update, time, "", kind(actual.get(j)), "no event", actual.get(j)));
            }
        }
        return result;
    }

    private boolean same(String e, String a) {
        if (e.equals(a)) {
            return true;
        }
        return !tolerance.isExact() && close(parse(e), parse(a));
    }

    private boolean close(JsonNode e, JsonNode a) {
        if (e.isObject() && a.isObject()) {
            if (e.size() != a.size()) {
                return false;
            }
            for (Iterator<String> names = e.fieldNames(); names.hasNext(); ) {
                String name = names.next();
                if (!a.has(name) || !(name.endsWith("Bits") || close(e.get(name), a.get(name)))) {
                    return false;
                }
            }
            return true;
        }
        if (e.isFloatingPointNumber() && a.isNumber() || e.isNumber() && a.isFloatingPointNumber()) {
            return tolerance.matches(FieldGroup.POSITION, e.doubleValue(), a.doubleValue());
        }
        return e.equals(a);
    }

    private static String kind(String event) {
        JsonNode kind = parse(event).get("kind");
        return kind == null ? "event" : kind.asText();
    }

    private static JsonNode parse(String event) {
        try {
            return MAPPER.readTree(event);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("a trace event is not JSON: " + event, e);
        }
    }
}
