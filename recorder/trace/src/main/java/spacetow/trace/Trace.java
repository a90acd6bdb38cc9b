package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.List;
import java.util.Map;
import java.util.NavigableMap;
import spacetow.input.InputFrame;

/**
 * A trace as read from a file: what it was recorded from, its inputs, recorded states, events
 * (per update, as their JSON text, which the deterministic writer makes comparable) and keyframes.
 *
 * @param inputs frame k-1 drove update k
 * @param updates the number of updates the run lasted: its last recorded state (or input, when no
 *     state was recorded)
 */
public record Trace(RunInfo run, Map<String, String> runMetadata, Map<String, String> environment,
        List<InputFrame> inputs, NavigableMap<Long, StateRecord> states, NavigableMap<Long, List<String>> events,
        NavigableMap<Long, JsonNode> keyframes, long updates, int stateEvery, int keyframeEvery) {

    /**
     * Inputs recorded after the last update with a state: only a trace cut short (recovered after
     * a killed recorder) has any, and they are not replayed because their updates may be incomplete.
     */
    public long inputsPastEnd() {
        return Math.max(0, inputs.size() - updates);
    }

    /** Number of events of every update. */
    public int eventCount() {
        int n = 0;
        for (List<String> list : events.values()) {
            n += list.size();
        }
        return n;
    }
}
