package spacetow.trace;

import java.util.Map;

/**
 * What a trace file says before its first update: what was run (the level or scene, checked
 * against its recorded hash), its run and environment metadata, and how often it recorded states
 * and keyframes. Read by {@link TraceRanges#header}, for readers that then read the trace's
 * updates a range at a time.
 *
 * @param stateEvery {@code state_every} of the run metadata
 * @param keyframeEvery {@code keyframe_every} of the run metadata (0: no keyframes by interval)
 */
public record TraceHeader(RunInfo run, Map<String, String> runMetadata, Map<String, String> environment,
        int stateEvery, int keyframeEvery) {
    public TraceHeader {
        runMetadata = Map.copyOf(runMetadata);
        environment = Map.copyOf(environment);
    }

    /** The update a branched trace starts after (its parent's, where its first keyframe is), or 0. */
    public long parentUpdate() {
        return run.parent() == null ? 0 : run.parent().update();
    }
}
