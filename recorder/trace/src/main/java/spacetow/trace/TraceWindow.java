package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.NavigableMap;
import java.util.TreeMap;
import spacetow.input.InputFrame;

/**
 * The messages of a trace read as {@link TraceContents} reads them, every one decoded and checked
 * the same way, but kept only for the updates not yet released ({@link TraceStream}): what it holds
 * is a window of the trace, not the trace.
 *
 * <p>Messages come in log-time order, which is their updates' order. A message for an update
 * already released would, in a trace read whole, have joined that update; since the update is
 * gone it is refused as out of order rather than silently dropped.
 */
final class TraceWindow extends TraceContents {
    /** Inputs taken out of {@link #inputs} (released), and released ones still at its front. */
    private int compacted;
    private int dropFrom;
    private final List<InputFrame> inputs = new ArrayList<>();
    private final NavigableMap<Long, StateRecord> states = new TreeMap<>();
    private final NavigableMap<Long, List<String>> events = new TreeMap<>();
    private final NavigableMap<Long, JsonNode> keyframes = new TreeMap<>();
    private final NavigableMap<Long, List<ContactRecord>> contacts = new TreeMap<>();
    private long released = -1;
    private long lastState = -1;
    private long lastNamed;

    /** @param firstUpdate the first update whose input is read (0 or 1: all of them) */
    TraceWindow(long firstUpdate) {
        super(firstUpdate);
        lastNamed = Math.max(0, firstUpdate - 1);
    }

    @Override
    void keep(InputFrame frame) {
        inOrder(inputCount() + 1, TraceFormat.INPUT);
        inputs.add(frame);
    }

    @Override
    int inputCount() {
        return skippedInputs() + compacted + inputs.size();
    }

    @Override
    void state(StateRecord state) {
        states.put(inOrder(state.update(), TraceFormat.STATE), state);
        lastState = Math.max(lastState, state.update());
    }

    @Override
    void event(long update, String json) {
        events.computeIfAbsent(inOrder(update, TraceFormat.EVENTS), k -> new ArrayList<>()).add(json);
    }

    @Override
    void keyframe(long update, JsonNode keyframe) {
        keyframes.put(inOrder(update, TraceFormat.KEYFRAMES), keyframe);
    }

    @Override
    void contacts(long update, List<ContactRecord> points) {
        contacts.put(inOrder(update, TraceFormat.CONTACTS), points);
    }

    @Override
    boolean hasKeyframe(long update) {
        return keyframes.containsKey(update);
    }

    private long inOrder(long update, String topic) {
        if (update <= released) {
            throw new TraceFormatException("channel " + topic + ": a message of update " + update
                    + " comes after the messages of update " + released + ", expected messages in update order");
        }
        lastNamed = Math.max(lastNamed, update);
        return update;
    }

    /** The last update with a recorded state, or -1 before the first. */
    long lastState() {
        return lastState;
    }

    /** The last update any message read so far names. */
    long lastNamed() {
        return lastNamed;
    }

    InputFrame input(long update) {
        long index = update - 1 - skippedInputs() - compacted;
        return update >= 1 && index >= dropFrom && index < inputs.size() ? inputs.get((int) index) : null;
    }

    StateRecord heldState(long update) {
        return states.get(update);
    }

    List<String> heldEvents(long update) {
        return events.getOrDefault(update, List.of());
    }

    JsonNode heldKeyframe(long update) {
        return keyframes.get(update);
    }

    Map.Entry<Long, JsonNode> keyframeAtOrBefore(long update) {
        return keyframes.floorEntry(update);
    }

    List<ContactRecord> heldContacts(long update) {
        return contacts.get(update);
    }

    /** Lets go of every record of updates up to {@code update}. */
    void release(long update) {
        if (update <= released) {
            return;
        }
        released = update;
        for (NavigableMap<Long, ?> map : List.of(states, events, keyframes, contacts)) {
            map.headMap(update, true).clear();
        }
        while (dropFrom < inputs.size() && skippedInputs() + compacted + dropFrom + 1 <= update) {
            dropFrom++;
        }
        // Compacted in bulk, so that releasing one update at a time costs no more than keeping them.
        if (dropFrom > 4096 && dropFrom * 2 > inputs.size()) {
            inputs.subList(0, dropFrom).clear();
            compacted += dropFrom;
            dropFrom = 0;
        }
    }
}
