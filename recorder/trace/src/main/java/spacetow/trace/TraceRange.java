package spacetow.trace;

/**
 * What {@link TraceRanges#read(spacetow.mcap.McapIndexedReader, TraceHeader, long, long, long, long)}
 * read of a range of updates: every message of its first update to {@code last}, which is the
 * range's asked end, or an earlier update when the messages read passed the byte budget there.
 *
 * @param trace the messages of the range as a {@link Trace}, or null when they hold no input and no
 *     state (the range lies past the trace's end)
 * @param last the last update whose messages were all read
 */
public record TraceRange(Trace trace, long last) {
}
