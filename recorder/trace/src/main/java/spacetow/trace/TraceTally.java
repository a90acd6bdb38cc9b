package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.List;
import java.util.Map;
import java.util.SortedMap;
import java.util.TreeMap;
import spacetow.input.InputFrame;

/**
 * The messages of a trace read as {@link TraceContents} reads them, every one decoded and checked
 * the same way, but counted instead of kept: what it holds does not grow with the trace, so a
 * reader that only summarises ({@code spacetow info}) holds one chunk at a time and the source text.
 *
 * <p>States and keyframes are counted by update as they come, in log-time order (their update's
 * order): a message for the update of the one before it is the same update again, as a whole read
 * keeps only the last of them.
 */
final class TraceTally extends TraceContents {
    private int inputs;
    private long states;
    private long lastState = -1;
    private long keyframes;
    private long lastKeyframe = -1;
    private final SortedMap<String, Integer> eventKinds = new TreeMap<>();

    TraceTally(long firstUpdate) {
        super(firstUpdate);
    }

    @Override
    void keep(InputFrame frame) {
        inputs++;
    }

    @Override
    int inputCount() {
        return skippedInputs() + inputs;
    }

    @Override
    void state(StateRecord state) {
        if (state.update() != lastState) {
            states++;
        }
        lastState = Math.max(lastState, state.update());
    }

    @Override
    void event(long update, String json) {
        eventKinds.merge(kind(json), 1, Integer::sum);
    }

    @Override
    void keyframe(long update, JsonNode keyframe) {
        if (update != lastKeyframe) {
            keyframes++;
        }
        lastKeyframe = update;
    }

    @Override
    void contacts(long update, List<ContactRecord> points) {
    }

    /** The overview of the trace read, as {@link TraceContents#trace} would make its {@link Trace}. */
    TraceOverview overview(Map<String, String> run, Map<String, String> environment) {
        RunInfo info = runInfo(run);
        long updates = states == 0 ? inputCount() : lastState;
        if (updates == 0) {
            throw new TraceFormatException("the trace has no /state or /input messages");
        }
        return new TraceOverview(info, run, environment, updates, states, keyframes, eventKinds,
                (int) TraceReader.number(run, "state_every"), (int) TraceReader.number(run, "keyframe_every"));
    }

    /** The kind field of an event's JSON text, which the trace writer always puts second; "?" without one. */
    private static String kind(String json) {
        int at = json.indexOf("\"kind\":\"");
        if (at < 0) {
            return "?";
        }
        int start = at + 8;
        int end = json.indexOf('"', start);
        return end < 0 ? "?" : json.substring(start, end);
    }
}
