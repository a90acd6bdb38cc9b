package spacetow.trace;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.function.LongFunction;
import java.util.function.ObjLongConsumer;
import spacetow.mcap.McapIndexedReader;
import spacetow.mcap.MessageQuery;
import spacetow.mcap.Metadata;
import spacetow.mcap.MetadataIndex;
import spacetow.mcap.ReadOptions;

/**
 * Reads a trace file of either format into a {@link Trace}, checking what a replay relies on: the
 * format version, that the embedded level matches its recorded hash, that inputs are contiguous
 * and that every message is well formed. Problems are {@link TraceFormatException}s naming the
 * channel, message and field; a damaged MCAP file raises the MCAP library's exception.
 */
public final class TraceReader {
    static final Set<String> TOPICS = Set.of(TraceFormat.INPUT, TraceFormat.STATE, TraceFormat.EVENTS,
            TraceFormat.SCENE, TraceFormat.KEYFRAMES, TraceFormat.CONTACTS);

    private TraceReader() {
    }

    public static Trace read(Path file) throws IOException {
        return read(file, ReadOptions.defaults());
    }

    /** Reads {@code file} within the MCAP reader limits of {@code limits} (chunk size). */
    public static Trace read(Path file, ReadOptions limits) throws IOException {
        try (McapIndexedReader reader = McapIndexedReader.open(file, limits)) {
            return read(reader);
        }
    }

    /**
     * The part of {@code file} a replay from update {@code from} needs: the scene, and every
     * message from the nearest keyframe at or before {@code from} to the end. Only the chunks that
     * hold those messages are read (through the file's indexes), so the cost does not grow with
     * what lies before the keyframe. Returns null when the trace has no keyframe there (none
     * recorded, or {@code from} before the first), for the caller to read the whole trace.
     */
    public static Trace readFrom(Path file, ReadOptions limits, long from) throws IOException {
        try (McapIndexedReader reader = McapIndexedReader.open(file, limits)) {
            Map<String, String> run = metadata(reader, TraceFormat.RUN_METADATA, true);
            version(run);
            long keyframe = keyframeAtOrBefore(run, from);
            return keyframe < 1 ? null : readWindow(reader, keyframe, Long.MAX_VALUE);
        }
    }

    /**
     * A window of an open trace: the scene, and every message of updates {@code first} to
     * {@code last} (both included; {@link Long#MAX_VALUE} for to the end), where {@code first} is
     * a keyframe's update or 0 for the start. Only the chunks that hold those messages are read,
     * through the file's indexes. The window is a {@link Trace} whose inputs, states, events and
     * keyframes are those of its updates (its {@link Trace#updates()} is its last state), or null
     * when {@code first} is not 0 and the trace has no keyframe there.
     */
    public static Trace readWindow(McapIndexedReader reader, long first, long last) throws IOException {
        Map<String, String> run = metadata(reader, TraceFormat.RUN_METADATA, true);
        Map<String, String> environment = metadata(reader, TraceFormat.ENVIRONMENT_METADATA, false);
        int version = version(run);
        Parent parent = TraceContents.parent(run);
        long start = parent == null ? 0 : parent.update();
        double deltaT = deltaT(run);
        TraceContents contents = new TraceContents(Math.max(first, start + 1));
        TraceMessages messages = TraceMessages.of(reader, version, contents);
        messages.read(reader, new MessageQuery(Set.of(TraceFormat.SCENE), 0, MessageQuery.NO_END));
        Set<String> rest = new TreeSet<>(TOPICS);
        rest.remove(TraceFormat.SCENE);
        long end = last == Long.MAX_VALUE ? MessageQuery.NO_END : TraceFormat.logTime(last + 1, deltaT);
        messages.read(reader, new MessageQuery(rest, TraceFormat.logTime(first, deltaT), end));
        messages.finish(reader);
        return first == 0 || contents.hasKeyframe(first) ? contents.trace(run, environment) : null;
    }

    /** The update of the nearest keyframe at or before {@code update} the run's interval gives, or 0. */
    static long keyframeAtOrBefore(Map<String, String> run, long update) {
        long every = number(run, "keyframe_every");
        Parent parent = TraceContents.parent(run);
        long start = parent == null ? 0 : parent.update();
        // A branched trace has a keyframe where it starts, whatever the interval.
        return Math.max(every > 0 ? update / every * every : 0, update >= start ? start : 0);
    }

    static double deltaT(Map<String, String> run) {
        return ConfigJson.read(TraceJson.parse(required(run, "world_config").getBytes(StandardCharsets.UTF_8),
                "metadata world_config"), "metadata world_config").deltaT();
    }

    /**
     * Hands every game event of an open trace to {@code sink} as it is read (its JSON text as
     * {@link Trace#events()} has it, and its update), keeping none of them: only the {@code /events}
     * messages are decoded (every chunk is still read once, since they are spread over all of them).
     */
    public static void events(McapIndexedReader reader, ObjLongConsumer<String> sink) throws IOException {
        Map<String, String> run = metadata(reader, TraceFormat.RUN_METADATA, true);
        int version = version(run);
        TraceContents forward = new TraceContents(0) {
            @Override
            void event(long update, String json) {
                sink.accept(json, update);
            }
        };
        TraceMessages.of(reader, version, forward).read(reader, new MessageQuery(Set.of(TraceFormat.EVENTS), 0,
                MessageQuery.NO_END));
    }

    /**
     * {@code file} walked update by update, one chunk at a time ({@link TraceStream}): its metadata
     * and scene are read and checked now, its updates as the caller walks them. The caller closes it.
     */
    public static TraceStream stream(Path file, ReadOptions limits) throws IOException {
        return streamAt(file, limits, 0);
    }

    /**
     * {@code file} walked from the keyframe of update {@code keyframe} on ({@link TraceStream#openAt}):
     * only the chunks from that keyframe's on are read, through the file's indexes. The caller closes it.
     */
    public static TraceStream streamAt(Path file, ReadOptions limits, long keyframe) throws IOException {
        McapIndexedReader reader = McapIndexedReader.open(file, limits);
        try {
            return TraceStream.openAt(file, reader, keyframe);
        } catch (IOException | RuntimeException e) {
            reader.close();
            throw e;
        }
    }

    /** The whole trace of an open reader (as {@link #read(Path, ReadOptions)}). */
    public static Trace read(McapIndexedReader reader) throws IOException {
        WholeRead<TraceContents> read = readAll(reader, TraceContents::new);
        return read.contents().trace(read.run(), read.environment());
    }

    /**
     * What {@code file} holds, counted while its messages are read one chunk at a time and let go
     * ({@link TraceTally}): every message is decoded and checked as {@link #read(Path, ReadOptions)}
     * checks it, but only the counts, the metadata and the source text are kept, so the memory
     * taken is that of a chunk, not of the trace.
     */
    public static TraceOverview overview(Path file, ReadOptions limits) throws IOException {
        try (McapIndexedReader reader = McapIndexedReader.open(file, limits)) {
            WholeRead<TraceTally> read = readAll(reader, TraceTally::new);
            return read.contents().overview(read.run(), read.environment());
        }
    }

    /** What a read of every message gives: the contents it filled and the run's metadata. */
    private record WholeRead<C extends TraceContents>(C contents, Map<String, String> run,
            Map<String, String> environment) {
    }

    /**
     * Reads every message of {@code reader} into the contents {@code contentsFrom} makes for the
     * first update whose input the trace holds.
     */
    private static <C extends TraceContents> WholeRead<C> readAll(McapIndexedReader reader,
            LongFunction<C> contentsFrom) throws IOException {
        Map<String, String> run = metadata(reader, TraceFormat.RUN_METADATA, true);
        Map<String, String> environment = metadata(reader, TraceFormat.ENVIRONMENT_METADATA, false);
        int version = version(run);
        // A branched trace's inputs start after its parent's update.
        Parent parent = TraceContents.parent(run);
        C contents = contentsFrom.apply(parent == null ? 0 : parent.update() + 1);
        TraceMessages messages = TraceMessages.of(reader, version, contents);
        messages.read(reader, new MessageQuery(TOPICS, 0, MessageQuery.NO_END));
        messages.finish(reader);
        return new WholeRead<>(contents, run, environment);
    }

    /** The format version of a trace's run metadata, or a format error when this reader does not know it. */
    public static int version(Map<String, String> run) {
        String text = run.get("format_version");
        int version;
        try {
            version = text == null ? -1 : Integer.parseInt(text);
        } catch (NumberFormatException e) {
            version = -1;
        }
        if (!TraceFormat.isKnown(version)) {
            throw new TraceFormatException("metadata format_version is " + (text == null ? "missing" : "'" + text + "'")
                    + ", expected " + TraceFormat.VERSION_1 + " or " + TraceFormat.VERSION
                    + " (a trace of a newer format needs a newer spacetow)");
        }
        return version;
    }

    static Map<String, String> metadata(McapIndexedReader reader, String name, boolean required)
            throws IOException {
        for (MetadataIndex index : reader.summary().metadataIndexes()) {
            if (index.name().equals(name)) {
                Metadata metadata = reader.readMetadata(index);
                return new TreeMap<>(metadata.metadata());
            }
        }
        if (required) {
            throw new TraceFormatException("no '" + name + "' metadata record: not a SpaceTow trace");
        }
        return new TreeMap<>();
    }

    static String required(Map<String, String> map, String key) {
        String value = map.get(key);
        if (value == null) {
            throw new TraceFormatException("metadata " + TraceFormat.RUN_METADATA + "." + key + " is missing");
        }
        return value;
    }

    static long number(Map<String, String> map, String key) {
        String value = required(map, key);
        try {
            return Long.parseLong(value);
        } catch (NumberFormatException e) {
            throw new TraceFormatException("metadata " + TraceFormat.RUN_METADATA + "." + key
                    + " must be an integer but was '" + value + "'");
        }
    }
}
