package spacetow.trace;

import java.util.AbstractList;
import java.util.List;
import java.util.RandomAccess;
import spacetow.input.InputFrame;

/**
 * The inputs of a trace read from a keyframe on ({@link TraceReader#readFrom}): indexed like the
 * whole list (frame k-1 drove update k), but holding only the frames from {@code first} on. The
 * earlier ones were never read; asking for one is a bug in the caller, which must resume at the
 * keyframe.
 */
final class InputsFrom extends AbstractList<InputFrame> implements RandomAccess {
    private final int first;
    private final List<InputFrame> frames;

    /** {@code frames.get(0)} is frame {@code first} (it drove update first + 1). */
    InputsFrom(int first, List<InputFrame> frames) {
        this.first = first;
        this.frames = frames;
    }

    @Override
    public InputFrame get(int index) {
        if (index < first) {
            throw new IllegalStateException("input of update " + (index + 1) + " was not read: the trace was read from"
                    + " update " + (first + 1));
        }
        return frames.get(index - first);
    }

    @Override
    public int size() {
        return first + frames.size();
    }

    /**
     * Equal to inputs read from the same update holding the same frames (two branches, or a
     * branch in two formats): the list's own equality would ask for the frames never read.
     */
    @Override
    public boolean equals(Object o) {
        return o instanceof InputsFrom other && first == other.first && frames.equals(other.frames);
    }

    @Override
    public int hashCode() {
        return 31 * first + frames.hashCode();
    }
}
