package spacetow.trace;

import java.util.Map;
import java.util.SortedMap;

/**
 * What a trace holds, counted without keeping it ({@link TraceReader#overview}): what it was
 * recorded from, how many updates, states, keyframes and events (per kind) it has, and its metadata.
 *
 * @param updates the number of updates the run lasted, as {@link Trace#updates()}
 * @param states how many updates have a recorded state, as {@code Trace.states().size()}
 * @param keyframes how many updates have a keyframe, as {@code Trace.keyframes().size()}
 * @param eventKinds the number of events of each kind (the {@code kind} of their JSON text), kinds sorted
 */
public record TraceOverview(RunInfo run, Map<String, String> runMetadata, Map<String, String> environment,
        long updates, long states, long keyframes, SortedMap<String, Integer> eventKinds, int stateEvery,
        int keyframeEvery) {

    /** The parent's update a branched trace continues from, or 0 for a trace that starts at the beginning. */
    public long parentUpdate() {
        return run.parent() == null ? 0 : run.parent().update();
    }

    /** The first update the trace holds: 1, or N + 1 for a trace branched at update N. */
    public long firstUpdate() {
        return parentUpdate() + 1;
    }

    /** Number of events of every update. */
    public long eventCount() {
        long n = 0;
        for (int count : eventKinds.values()) {
            n += count;
        }
        return n;
    }
}
