package spacetow.trace;

import java.io.IOException;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import spacetow.mcap.McapIndexedReader;
import spacetow.mcap.MessageCursor;
import spacetow.mcap.MessageQuery;
import spacetow.mcap.MessageView;

/**
 * A trace read a range of updates at a time through the file's chunk and message indexes, for a
 * reader that moves about in it (the desktop viewer): the header once ({@link #header}), then any
 * range of updates ({@link #read}), each decoded and checked as {@link TraceReader#read} checks a
 * whole trace. Only the chunks that can hold a range's messages are read, so what a range costs
 * is its own share of the file, wherever it lies.
 */
public final class TraceRanges {
    /** Every channel of a trace's updates (all but the scene, which the header holds). */
    private static final Set<String> UPDATE_TOPICS;

    static {
        Set<String> topics = new TreeSet<>(TraceReader.TOPICS);
        topics.remove(TraceFormat.SCENE);
        UPDATE_TOPICS = Set.copyOf(topics);
    }

    private TraceRanges() {
    }

    /**
     * The header of an open trace: its metadata and its {@code /scene} message (with the level or
     * scene file it names), checked. The scene is the first message (log time 0), so only the
     * chunks holding messages of log time 0 are read.
     */
    public static TraceHeader header(McapIndexedReader reader) throws IOException {
        Map<String, String> run = TraceReader.metadata(reader, TraceFormat.RUN_METADATA, true);
        Map<String, String> environment = TraceReader.metadata(reader, TraceFormat.ENVIRONMENT_METADATA, false);
        TraceContents contents = new TraceContents(0);
        TraceMessages messages = TraceMessages.of(reader, TraceReader.version(run), contents);
        messages.read(reader, new MessageQuery(Set.of(TraceFormat.SCENE), 0, 1));
        messages.finish(reader);
        return new TraceHeader(contents.runInfo(run), run, environment,
                (int) TraceReader.number(run, "state_every"), (int) TraceReader.number(run, "keyframe_every"));
    }

    /**
     * Every message of updates {@code first} to {@code last} (both included; {@code first} any
     * update, 0 for the start) of the trace whose header is {@code header}, as a {@link Trace}
     * whose inputs, states, events, keyframes and contacts are those of the range (its
     * {@link Trace#updates()} is its last state, or its last input when it holds no state). Null
     * when the range holds no input and no state (it lies past the trace's end).
     */
    public static Trace read(McapIndexedReader reader, TraceHeader header, long first, long last) throws IOException {
        return read(reader, header, first, last, Long.MAX_VALUE, Long.MAX_VALUE).trace();
    }

    /**
     * As {@link #read(McapIndexedReader, TraceHeader, long, long)}, but the range ends early, at
     * the update in which the messages read pass {@code budget} bytes (their data as stored,
     * uncompressed): that update's messages are all read, the next update's none, so the range
     * holds whole updates, at least its first, and decodes at most {@code budget} bytes plus one
     * update's. One update whose messages alone pass {@code updateLimit} bytes is refused.
     */
    public static TraceRange read(McapIndexedReader reader, TraceHeader header, long first, long last, long budget,
            long updateLimit) throws IOException {
        if (first < 0 || last < first) {
            throw new IllegalArgumentException("a range of updates from " + first + " to " + last);
        }
        double deltaT = header.run().config().deltaT();
        TraceContents contents = new TraceContents(Math.max(first, header.parentUpdate() + 1));
        TraceMessages messages = TraceMessages.of(reader, TraceReader.version(header.runMetadata()), contents);
        long end = last == Long.MAX_VALUE ? MessageQuery.NO_END : TraceFormat.logTime(last + 1, deltaT);
        MessageCursor cursor = reader.messages(new MessageQuery(UPDATE_TOPICS, TraceFormat.logTime(first, deltaT), end));
        long bytes = 0;
        long updateBytes = 0;
        long updateTime = -1;
        for (MessageView view = cursor.next(); view != null; view = cursor.next()) {
            long time = view.message().logTime();
            if (time != updateTime) {
                if (bytes > budget) {
                    return new TraceRange(contents.range(header), updateAt(updateTime, deltaT, first, last));
                }
                updateTime = time;
                updateBytes = 0;
            }
            int size = view.message().data().length;
            bytes += size;
            updateBytes += size;
            if (updateBytes > updateLimit) {
                throw new TraceFormatException("the messages of update " + updateAt(time, deltaT, first, last)
                        + " pass " + updateLimit + " bytes, expected at most " + updateLimit
                        + " bytes of messages per update (the chunk limit)");
            }
            messages.add(view);
        }
        return new TraceRange(contents.range(header), last);
    }

    /** The last update of {@code first..last} whose log time is at or before {@code logTime}. */
    private static long updateAt(long logTime, double deltaT, long first, long last) {
        long update = Math.max(first, Math.min(last, Math.round(logTime / (deltaT * 1e9))));
        while (update > first && TraceFormat.logTime(update, deltaT) > logTime) {
            update--;
        }
        while (update < last && TraceFormat.logTime(update + 1, deltaT) <= logTime) {
            update++;
        }
        return update;
    }
}
