package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.List;
import java.util.Map;
import java.util.NavigableMap;
import java.util.TreeMap;
import spacetow.input.InputFrame;

/**
 * A trace as read from a file: what it was recorded from, its inputs, recorded states, events
 * (per update, as their JSON text, which the deterministic writer makes comparable) and keyframes.
 *
 * @param inputs frame k-1 drove update k
 * @param updates the number of updates the run lasted: its last recorded state (or input, when no
 *     state was recorded)
 * @param contacts per update, its contact points (empty unless recorded with contacts)
 */
public record Trace(RunInfo run, Map<String, String> runMetadata, Map<String, String> environment,
        List<InputFrame> inputs, NavigableMap<Long, StateRecord> states, NavigableMap<Long, List<String>> events,
        NavigableMap<Long, JsonNode> keyframes, long updates, int stateEvery, int keyframeEvery,
        NavigableMap<Long, List<ContactRecord>> contacts) {

    /** A trace without contacts. */
    public Trace(RunInfo run, Map<String, String> runMetadata, Map<String, String> environment, List<InputFrame> inputs,
            NavigableMap<Long, StateRecord> states, NavigableMap<Long, List<String>> events,
            NavigableMap<Long, JsonNode> keyframes, long updates, int stateEvery, int keyframeEvery) {
        this(run, runMetadata, environment, inputs, states, events, keyframes, updates, stateEvery, keyframeEvery,
                new TreeMap<>());
    }

    /**
     * The first update the trace holds: 1, or for a trace branched from another at update N
     * ({@code record --from-trace}), N + 1.
     */
    public long firstUpdate() {
        return parentUpdate() + 1;
    }

    /** The parent's update a branched trace continues from (its first keyframe), or 0 for a trace that starts at the beginning. */
    public long parentUpdate() {
        return run.parent() == null ? 0 : run.parent().update();
    }

    /**
     * The state-hash definition its hashes were made with (metadata {@code hash_version}), or 0
     * when the trace does not say (recorded before the key was written, or not a number).
     */
    public int hashDefinition() {
        String value = runMetadata.get(TraceFormat.HASH_VERSION);
        return value != null && value.matches("[1-9][0-9]{0,8}") ? Integer.parseInt(value) : 0;
    }

    /** Whether the trace was recorded with contacts ({@code /contacts} on every update). */
    public boolean hasContacts() {
        return "true".equals(runMetadata.get("contacts"));
    }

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
