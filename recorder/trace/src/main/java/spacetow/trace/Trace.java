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
        NavigableMap<Long, List<ContactRecord>> contacts) implements TraceUpdates {

    /** A trace without contacts. */
    public Trace(RunInfo run, Map<String, String> runMetadata, Map<String, String> environment, List<InputFrame> inputs,
            NavigableMap<Long, StateRecord> states, NavigableMap<Long, List<String>> events,
            NavigableMap<Long, JsonNode> keyframes, long updates, int stateEvery, int keyframeEvery) {
        this(run, runMetadata, environment, inputs, states, events, keyframes, updates, stateEvery, keyframeEvery,
                new TreeMap<>());
    }

    @Override
    public long inputsPastEnd() {
        return Math.max(0, inputs.size() - updates);
    }

    @Override
    public boolean has(long update) {
        return update <= updates;
    }

    /** The input of {@code update}; a branched trace holds none before its first update (they are its parent's). */
    @Override
    public InputFrame input(long update) {
        return update >= firstUpdate() && update - 1 < inputs.size() ? inputs.get((int) (update - 1)) : null;
    }

    @Override
    public StateRecord state(long update) {
        return states.get(update);
    }

    @Override
    public List<String> events(long update) {
        return events.getOrDefault(update, List.of());
    }

    @Override
    public JsonNode keyframe(long update) {
        return keyframes.get(update);
    }

    @Override
    public Map.Entry<Long, JsonNode> keyframeAtOrBefore(long update) {
        return keyframes.floorEntry(update);
    }

    @Override
    public List<ContactRecord> contacts(long update) {
        return contacts.get(update);
    }

    /** A trace read whole keeps everything: nothing to let go of. */
    @Override
    public void release(long update) {
    }

    @Override
    public long finish() {
        return updates;
    }

    @Override
    public long lastHeld() {
        long last = Math.max(updates, inputs.size());
        for (NavigableMap<Long, ?> map : List.of(states, events, keyframes, contacts)) {
            last = map.isEmpty() ? last : Math.max(last, map.lastKey());
        }
        return last;
    }

    @Override
    public long expectedUpdates() {
        return updates;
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
