package spacetow.desktop;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.Closeable;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.Map;
import java.util.NavigableMap;
import spacetow.mcap.ChunkIndex;
import spacetow.mcap.McapIndexedReader;
import spacetow.mcap.ReadOptions;
import spacetow.mcap.Statistics;
import spacetow.trace.RunInfo;
import spacetow.trace.Trace;
import spacetow.trace.TraceFormatException;
import spacetow.trace.TraceHeader;
import spacetow.trace.TraceRange;
import spacetow.trace.TraceRanges;
import spacetow.trace.TraceReader;

/**
 * What {@link TracePlayback} reads of a trace, a window at a time: a range of updates read through
 * the file's chunk and message indexes ({@link TraceRanges#read}) when playback first needs one of
 * them, so that a seek reads only the chunks of the window it lands in and memory holds one
 * window, not the trace. Windows start at a keyframe (or the start) and end at the next one, or
 * sooner: a window is asked for about {@link #WINDOW_BYTES} of the trace's uncompressed messages
 * at the trace's average bytes per update (judged from the chunk indexes' sizes, at least one
 * update and at most {@link #MAX_SPAN}), and it ends earlier, at the update in which the messages
 * actually decoded pass {@link #WINDOW_BYTES} ({@link TraceRanges#read(McapIndexedReader,
 * TraceHeader, long, long, long, long)}), the next window starting after it. So reading one decodes
 * at most {@link #WINDOW_BYTES} plus one update's messages whatever the keyframe interval and
 * wherever the trace's bytes lie (a burst of large messages in a stretch of updates is read as
 * several windows), and a trace without keyframes is read the same way. One update whose messages
 * alone pass the chunk limit ({@link ReadOptions#maxChunkBytes()}) is refused. Of a window read
 * only the inputs, state hashes and keyframes are kept ({@link UpdateWindow}).
 *
 * <p>Opening reads the header (metadata and scene, once), then the trace's length from its last
 * window: the one ending at the last log time the summary or the chunk indexes give, walking back
 * while it holds inputs but no state. A file whose stated end holds nothing (a damaged summary) is
 * walked forward instead, a window at a time, to its last state. Opening also reads the game events
 * once, keeping only the timeline's marks of them (at most {@link TimelineMarks#CAP} updates), and
 * the keyframes are a grid of the declared interval ({@link Keyframes}), so that what stays in
 * memory does not grow with the trace. A {@link Trace} already in memory is one window. Not thread-safe: the playback's thread drives it.
 */
public final class TraceWindows implements Closeable {
    /** The uncompressed messages' bytes past which a window ends (at the end of the update passing it). */
    static final long WINDOW_BYTES = 2L << 20;
    /** The most updates one window spans, whatever the trace's size per update. */
    static final long MAX_SPAN = 1L << 16;
    /** Updates per window when the file gives no chunk sizes to judge by (messages outside chunks). */
    private static final long UNSIZED_SPAN = 256;

    /** The file being read, or null for a trace already in memory. */
    private final Reading reading;
    private final RunInfo run;
    private final long length;
    /** The update the trace starts after: 0, or a branch's parent update. */
    private final long start;
    private final Keyframes keyframes;
    /** The timeline's marks of the trace's events, capped ({@link TimelineMarks}). */
    private final NavigableMap<Long, String> marks;
    /** The window read last. */
    private UpdateWindow window;

    private TraceWindows(Reading reading, RunInfo run, long length, long start, Keyframes keyframes,
            NavigableMap<Long, String> marks, UpdateWindow window) {
        this.reading = reading;
        this.run = run;
        this.length = length;
        this.start = start;
        this.keyframes = keyframes;
        this.marks = marks;
        this.window = window;
    }

    /** A trace already read whole: one window of every update. */
    static TraceWindows whole(Trace trace) {
        return new TraceWindows(null, trace.run(), trace.updates(), trace.parentUpdate(), Keyframes.of(trace.keyframes().navigableKeySet()), Timeline.marks(trace.events()),
                UpdateWindow.of(trace, 0, trace.updates()));
    }

    /** The trace in {@code file}, read within {@code limits} a window at a time (see {@link #open(McapIndexedReader)}). */
    public static TraceWindows open(Path file, ReadOptions limits) throws IOException {
        McapIndexedReader reader = McapIndexedReader.open(file, limits);
        try {
            return open(reader, limits.maxChunkBytes());
        } catch (IOException | RuntimeException e) {
            reader.close();
            throw e;
        }
    }

    /** The trace of an open reader, within the default chunk limit (see {@link #open(McapIndexedReader, long)}). */
    static TraceWindows open(McapIndexedReader reader) throws IOException {
        return open(reader, ReadOptions.DEFAULT_MAX_CHUNK_BYTES);
    }

    /**
     * The trace of an open reader, read a window at a time from now on, refusing an update whose
     * messages pass {@code updateLimit} bytes; the reader stays open until {@link #close}.
     */
    static TraceWindows open(McapIndexedReader reader, long updateLimit) throws IOException {
        TraceHeader header = TraceRanges.header(reader);
        long start = header.parentUpdate();
        long named = lastNamedUpdate(reader, header.run().config().deltaT());
        Reading reading = new Reading(reader, header, span(reader, Math.max(1, named - start)), updateLimit);
        UpdateWindow tail = reading.tail(named);
        long length = tail.lastState() > 0 ? tail.lastState() : tail.lastInput();
        TimelineMarks marks = new TimelineMarks();
        TraceReader.events(reader, marks);
        return new TraceWindows(reading, header.run(), length, start, Keyframes.grid(start, header.keyframeEvery(), length), marks.marks(), tail);
    }

    /** The update of the last log time the statistics or the chunk indexes give (0 when they give none). */
    private static long lastNamedUpdate(McapIndexedReader reader, double deltaT) {
        Statistics statistics = reader.statistics();
        long end = statistics == null ? 0 : statistics.messageEndTime();
        for (ChunkIndex chunk : reader.summary().chunkIndexes()) {
            if (Long.compareUnsigned(chunk.messageEndTime(), end) > 0) {
                end = chunk.messageEndTime();
            }
        }
        double nanos = end >= 0 ? end : 0x1p64 + end;
        return Math.round(nanos / (deltaT * 1e9));
    }

    /** Updates per window: about {@link #WINDOW_BYTES} at the file's uncompressed bytes per update. */
    private static long span(McapIndexedReader reader, long updates) {
        double bytes = 0;
        for (ChunkIndex chunk : reader.summary().chunkIndexes()) {
            bytes += chunk.uncompressedSize() >= 0 ? chunk.uncompressedSize() : 0x1p64 + chunk.uncompressedSize();
        }
        if (bytes == 0) {
            return UNSIZED_SPAN;
        }
        double fit = WINDOW_BYTES / (bytes / updates);
        return (long) Math.max(1, Math.min(MAX_SPAN, fit));
    }

    /**
     * What reading windows needs: the open file, the trace's header, the updates a window is asked
     * for ({@code span}, at most) and the most bytes of messages one update may have.
     */
    private record Reading(McapIndexedReader reader, TraceHeader header, long span, long updateLimit) {
        /**
         * The window holding the trace's last state: the last one with a state of those from
         * {@code named - span} to {@code named}, or, while those hold inputs but no state, of the
         * ones before them; the trace's inputs alone when it has no state at all. Walked forward
         * from the start when the stated end holds nothing.
         */
        UpdateWindow tail(long named) throws IOException {
            long start = header.parentUpdate();
            UpdateWindow last = null;
            for (long to = Math.max(named, start + 1); to > start;) {
                long from = Math.max(start, to - span);
                UpdateWindow window = lastOf(from, to);
                if (window.lastState() == 0 && window.lastInput() == 0) {
                    return forward();
                }
                if (window.lastState() > 0) {
                    return window;
                }
                last = last == null ? window : last;
                to = from - 1;
            }
            return last;
        }

        /** The window holding the trace's last state (or last input), found by reading windows from its start. */
        private UpdateWindow forward() throws IOException {
            UpdateWindow lastState = null;
            UpdateWindow lastInput = null;
            for (long from = header.parentUpdate();; from += span) {
                UpdateWindow window = lastOf(from, from + span);
                if (window.lastState() == 0 && window.lastInput() == 0) {
                    break;
                }
                lastState = window.lastState() > 0 ? window : lastState;
                lastInput = window;
            }
            if (lastInput == null) {
                throw new TraceFormatException("the trace has no /state or /input messages");
            }
            return lastState != null ? lastState : lastInput;
        }

        /**
         * Of the windows read one after another from {@code from} until one reaches {@code to}, the
         * last holding a state, else the last holding an input, else the last.
         */
        private UpdateWindow lastOf(long from, long to) throws IOException {
            UpdateWindow withState = null;
            UpdateWindow withInput = null;
            UpdateWindow window;
            long next = from;
            do {
                window = read(next, to);
                withState = window.lastState() > 0 ? window : withState;
                withInput = window.lastInput() > 0 ? window : withInput;
                next = window.last() + 1;
            } while (window.last() < to);
            return withState != null ? withState : withInput != null ? withInput : window;
        }

        /** The updates from {@code from} to {@code to}, or fewer: those the window's byte budget reaches. */
        UpdateWindow read(long from, long to) throws IOException {
            TraceRange range = TraceRanges.read(reader, header, from, to, WINDOW_BYTES, updateLimit);
            return UpdateWindow.of(range.trace(), from, range.last());
        }
    }

    /** What was run: level or scene, configuration, seed, inputs. */
    public RunInfo run() {
        return run;
    }

    /** The timeline's marks of the trace's events, by update (gathered when it was opened, capped as {@link TimelineMarks} says). */
    NavigableMap<Long, String> marks() {
        return marks;
    }

    /** The trace's updates: its last recorded state. */
    long length() {
        return length;
    }

    /** The update the trace starts after: 0, or for a branch its parent's update, whose keyframe it starts with. */
    long start() {
        return start;
    }

    /** Update numbers of the trace's keyframes. */
    Keyframes keyframes() {
        return keyframes;
    }

    /**
     * A window holding update {@code update}'s input, state and keyframe (1 ≤ update ≤ length): the
     * one of the grid of the reading's span of updates from the keyframe before it, or when a window ended
     * early (its byte budget spent) the ones that follow it up to {@code update}.
     */
    UpdateWindow holding(long update) {
        if (!window.holds(update)) {
            Long keyframe = keyframes.floor(update - 1);
            long base = keyframe == null ? 0 : keyframe;
            long grid = base + (update - 1 - base) / reading.span() * reading.span();
            boolean follows = window.last() >= grid && window.last() < update;
            load(follows ? window.last() + 1 : grid);
            while (!window.holds(update)) {
                load(window.last() + 1);
            }
        }
        return window;
    }

    /** The keyframe at or before {@code update} and its JSON, or null when there is none (or it was not recorded). */
    Map.Entry<Long, JsonNode> keyframeAtOrBefore(long update) {
        Long keyframe = keyframes.floor(update);
        if (keyframe == null) {
            return null;
        }
        if (!window.holds(keyframe)) {
            load(keyframe);
        }
        JsonNode json = window.keyframe(keyframe);
        return json == null ? null : Map.entry(keyframe, json);
    }

    /**
     * Reads the window from update {@code from} to the next keyframe, at most the reading's span of
     * updates on, or fewer when its messages pass {@link #WINDOW_BYTES}.
     */
    private void load(long from) {
        Long next = keyframes.higher(from);
        long to = Math.max(from, Math.min(Math.min(from + reading.span(), length), next == null ? Long.MAX_VALUE : next));
        try {
            window = reading.read(from, to);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read the trace's updates from " + from + " on: " + e.getMessage(), e);
        }
    }

    @Override
    public void close() throws IOException {
        if (reading != null) {
            reading.reader().close();
        }
    }
}
