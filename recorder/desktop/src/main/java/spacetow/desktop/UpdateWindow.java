package spacetow.desktop;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.BitSet;
import java.util.NavigableMap;
import java.util.TreeMap;
import spacetow.input.InputFrame;
import spacetow.trace.StateRecord;
import spacetow.trace.Trace;

/**
 * What playback needs of a range of a trace's updates, {@link #first()} to {@link #last()} (both
 * included): each update's input and recorded state hash, and the keyframes in the range. The
 * states' body rows are let go once read, so a window holds about 16 bytes per update and its
 * keyframes (at most two when a range lies between keyframes).
 */
final class UpdateWindow {
    private final long first;
    private final long last;
    private final InputFrame[] inputs;
    private final long[] hashes;
    private final BitSet hashed;
    private final NavigableMap<Long, JsonNode> keyframes;
    private final long lastState;
    private final long lastInput;

    private UpdateWindow(long first, long last, Trace read) {
        this.first = first;
        this.last = last;
        int size = Math.toIntExact(last - first + 1);
        this.inputs = new InputFrame[size];
        this.hashes = new long[size];
        this.hashed = new BitSet(size);
        this.keyframes = new TreeMap<>();
        long states = 0;
        long frames = 0;
        if (read != null) {
            for (long update = Math.max(first, read.firstUpdate()); update <= last; update++) {
                int i = (int) (update - first);
                inputs[i] = read.input(update);
                frames = inputs[i] != null ? update : frames;
            }
            for (StateRecord state : read.states().subMap(first, true, last, true).values()) {
                hashes[(int) (state.update() - first)] = state.hash();
                hashed.set((int) (state.update() - first));
                states = state.update();
            }
            keyframes.putAll(read.keyframes().subMap(first, true, last, true));
        }
        this.lastState = states;
        this.lastInput = frames;
    }

    /** The updates {@code first} to {@code last} of {@code read} (a range read from the trace, a whole trace, or null for none). */
    static UpdateWindow of(Trace read, long first, long last) {
        return new UpdateWindow(first, last, read);
    }

    long first() {
        return first;
    }

    long last() {
        return last;
    }

    /** Whether {@code update} lies in the window. */
    boolean holds(long update) {
        return update >= first && update <= last;
    }

    /** The input that drove {@code update}, or null when the trace holds none for it. */
    InputFrame input(long update) {
        return holds(update) ? inputs[(int) (update - first)] : null;
    }

    /** Whether the trace recorded the state after {@code update}. */
    boolean hasState(long update) {
        return holds(update) && hashed.get((int) (update - first));
    }

    /** The recorded state hash after {@code update} (when {@link #hasState}). */
    long stateHash(long update) {
        return hashes[(int) (update - first)];
    }

    /** The keyframe of {@code update} as its JSON object, or null. */
    JsonNode keyframe(long update) {
        return keyframes.get(update);
    }

    /** The last update of the window with a recorded state, or 0 when it has none. */
    long lastState() {
        return lastState;
    }

    /** The last update of the window with a recorded input, or 0 when it has none. */
    long lastInput() {
        return lastInput;
    }
}
