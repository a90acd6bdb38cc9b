package spacetow.trace;

/**
 * The outcome of a replay.
 *
 * @param firstCompared the first update compared (1, or the --from update)
 * @param lastUpdate the last update simulated
 * @param resumedFrom the keyframe update the replay started from (0 = from the start)
 * @param statesCompared recorded states compared
 * @param divergence the first difference, or null when the re-simulation matched the trace
 * @param hashes the re-simulation's state hash after update k at index k (0 where not simulated);
 *     empty from a replay that keeps none ({@link Replayer#walking})
 * @param hashNote one line when the trace's hashes were not compared (another state-hash
 *     definition) and states were compared by their bits instead; null when they were compared
 */
public record ReplayResult(long firstCompared, long lastUpdate, long resumedFrom, long statesCompared,
        Divergence divergence, long[] hashes, String hashNote) {
    public boolean matches() {
        return divergence == null;
    }

    /** Updates the replay simulated: from the keyframe it resumed at (or the start) to the last. */
    public long updatesSimulated() {
        return lastUpdate - resumedFrom;
    }
}
