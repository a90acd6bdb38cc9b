package spacetow.desktop;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.Closeable;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.Collections;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.NavigableMap;
import java.util.NavigableSet;
import java.util.TreeSet;
import spacetow.mcap.McapIndexedReader;
import spacetow.mcap.ReadOptions;
import spacetow.trace.RunInfo;
import spacetow.trace.Trace;
import spacetow.trace.TraceReader;

/**
 * What {@link TracePlayback} reads of a trace, a window at a time: the updates from one keyframe to
 * the next (both included), read through the file's chunk and message indexes
 * ({@link TraceReader#readWindow}) when playback first needs one of them, so that a seek reads
 * only the chunks of the window it lands in (and the scene's), and memory holds one window, not
 * the trace. The trace's length comes from reading its last window. A trace without keyframes, or
 * one whose last keyframe is missing, is read whole once, as is a {@link Trace} already in memory.
 * Opening also reads the game events once (for the viewer's timeline), keeping only them. Not
 * thread-safe: the playback's thread drives it.
 */
public final class TraceWindows implements Closeable {
    private final McapIndexedReader reader;
    private final RunInfo run;
    private final long length;
    /** The update the trace starts after: 0, or a branch's parent update. */
    private final long start;
    private final NavigableSet<Long> keyframes;
    private final NavigableMap<Long, List<String>> events;
    /** The window read last: it holds updates {@link #first} to {@link #last}. */
    private Trace window;
    private long first;
    private long last;

    private TraceWindows(McapIndexedReader reader, RunInfo run, long length, long start, NavigableSet<Long> keyframes,
            NavigableMap<Long, List<String>> events, Trace window, long first, long last) {
        this.reader = reader;
        this.run = run;
        this.length = length;
        this.start = start;
        this.keyframes = keyframes;
        this.events = events;
        this.window = window;
        this.first = first;
        this.last = last;
    }

    /** A trace already read whole: one window of every update. */
    static TraceWindows whole(Trace trace) {
        return new TraceWindows(null, trace.run(), trace.updates(), trace.parentUpdate(),
                Collections.unmodifiableNavigableSet(new TreeSet<>(trace.keyframes().navigableKeySet())), trace.events(),
                trace, 0, Long.MAX_VALUE);
    }

    /** The trace in {@code file}, read within {@code limits} a window at a time (see {@link #open(McapIndexedReader)}). */
    public static TraceWindows open(Path file, ReadOptions limits) throws IOException {
        McapIndexedReader reader = McapIndexedReader.open(file, limits);
        try {
            return open(reader);
        } catch (IOException | RuntimeException e) {
            reader.close();
            throw e;
        }
    }

    /**
     * The trace of an open reader, read a window at a time from now on; the reader stays open until
     * {@link #close}. A trace that cannot be read by windows is read whole now.
     */
    static TraceWindows open(McapIndexedReader reader) throws IOException {
        Trace tail = TraceReader.readLastWindow(reader);
        if (tail == null) {
            TraceWindows whole = whole(TraceReader.read(reader));
            reader.close();
            return whole;
        }
        long start = tail.parentUpdate();
        long every = tail.keyframeEvery();
        NavigableSet<Long> keyframes = new TreeSet<>();
        if (start > 0) {
            keyframes.add(start);
        }
        for (long k = (start / every + 1) * every; k <= tail.updates(); k += every) {
            keyframes.add(k);
        }
        return new TraceWindows(reader, tail.run(), tail.updates(), start, Collections.unmodifiableNavigableSet(keyframes),
                TraceReader.events(reader), tail, keyframes.floor(tail.updates()), Long.MAX_VALUE);
    }

    /** What was run: level or scene, configuration, seed, inputs. */
    public RunInfo run() {
        return run;
    }

    /** Every game event of the trace, by update (read when it was opened). */
    NavigableMap<Long, List<String>> events() {
        return events;
    }

    /** The trace's updates: its last recorded state. */
    long length() {
        return length;
    }

    /** The update the trace starts after: 0, or for a branch its parent's update, whose keyframe it starts with. */
    long start() {
        return start;
    }

    /** Update numbers of the trace's keyframes, ascending. */
    NavigableSet<Long> keyframes() {
        return keyframes;
    }

    /** A window holding update {@code update}'s input, state and keyframe (1 ≤ update ≤ length). */
    Trace holding(long update) {
        if (update < first || update > last) {
            Long keyframe = keyframes.floor(update - 1);
            load(keyframe == null ? 0 : keyframe);
        }
        return window;
    }

    /** The keyframe at or before {@code update} and its JSON, or null when there is none (or it was not recorded). */
    Map.Entry<Long, JsonNode> keyframeAtOrBefore(long update) {
        Long keyframe = keyframes.floor(update);
        if (keyframe == null) {
            return null;
        }
        if (keyframe < first || keyframe > last) {
            load(keyframe);
        }
        JsonNode json = window.keyframes().get(keyframe);
        return json == null ? null : Map.entry(keyframe, json);
    }

    /** Reads the window from keyframe {@code from} (0: the start) to the next keyframe. */
    private void load(long from) {
        Long next = keyframes.higher(from);
        long to = next == null ? Long.MAX_VALUE : next;
        try {
            Trace read = TraceReader.readWindow(reader, from, to);
            // a keyframe missing from the file (a damaged trace): the updates from the start are read instead
            window = read != null ? read : TraceReader.readWindow(reader, 0, to);
            first = read != null ? from : 0;
            last = to;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read the trace's updates from " + from + " on: " + e.getMessage(), e);
        }
    }

    @Override
    public void close() throws IOException {
        if (reader != null) {
            reader.close();
        }
    }

}
