package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.Closeable;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Map;
import java.util.Set;
import java.util.function.DoubleToLongFunction;
import java.util.function.LongConsumer;
import spacetow.mcap.McapIndexedReader;
import spacetow.mcap.MessageCursor;
import spacetow.mcap.MessageQuery;
import spacetow.mcap.MessageView;
import spacetow.mcap.ReadOptions;

/**
 * Where a replay from an update ({@code replay --from}) starts reading: the trace walked
 * ({@link TraceStream}) from the keyframe it resumes at, found through the file's indexes, so that
 * neither the time nor the memory it takes grows with what lies before that keyframe.
 *
 * <p>The keyframe is the one the run's {@code keyframe_every} puts at or before the update (a
 * branched trace's first at the latest). When the trace lacks it, the last keyframe message before
 * the update is looked up (only {@code /keyframes} messages are read for that, one chunk at a
 * time). When none can be restored (a game keyframe of an older recording, without the session's
 * state), the replay re-simulates from the start, walking the whole trace a window at a time and
 * checking every keyframe on the way. Either way what is held is a chunk and the updates between
 * two recorded states, not the trace.
 */
public final class ReplayStart implements Closeable {
    private final TraceStream trace;
    private final long from;
    /** The keyframe the replay resumes at, or null for a replay from the start. */
    private final Map.Entry<Long, JsonNode> keyframe;
    /** A keyframe lies at or before {@code from} but cannot be restored: the replay starts at update 1. */
    private final boolean keyframeNotRestorable;

    private ReplayStart(TraceStream trace, long from, Map.Entry<Long, JsonNode> keyframe,
            boolean keyframeNotRestorable) {
        this.trace = trace;
        this.from = from;
        this.keyframe = keyframe;
        this.keyframeNotRestorable = keyframeNotRestorable;
    }

    /**
     * {@code file} opened for a replay from the update {@code from} gives for the run's seconds per
     * update (a time or an update number). A {@code from} outside the trace is an
     * {@link IllegalArgumentException} saying which updates it holds.
     */
    public static ReplayStart open(Path file, ReadOptions limits, DoubleToLongFunction from) throws IOException {
        long update;
        long keyframe;
        try (McapIndexedReader reader = McapIndexedReader.open(file, limits)) {
            Map<String, String> run = TraceReader.metadata(reader, TraceFormat.RUN_METADATA, true);
            TraceReader.version(run);
            update = from.applyAsLong(TraceReader.deltaT(run));
            Parent parent = TraceContents.parent(run);
            long first = parent == null ? 1 : parent.update() + 1;
            keyframe = update > 1 && update >= first ? TraceReader.keyframeAtOrBefore(run, update) : 0;
        }
        if (keyframe < 1) {
            return fromStart(file, limits, update, false);
        }
        TraceStream at = TraceReader.streamAt(file, limits, keyframe);
        try {
            // Only the keyframe is read before the replay starts: the updates after it are walked,
            // not read ahead to the first one compared (a keyframe interval of them would be held).
            if (!at.has(keyframe)) {
                at.close();
                throw outside(file, limits, update);
            }
            if (at.keyframe(keyframe) == null) {
                // No keyframe where the interval puts one: the last one recorded before it, if any.
                at.close();
                keyframe = lastKeyframeBefore(file, limits, at.run().config().deltaT(), keyframe);
                if (keyframe < 1) {
                    return fromStart(file, limits, update, false);
                }
                at = TraceReader.streamAt(file, limits, keyframe);
                at.has(keyframe);
            }
            JsonNode resumed = at.keyframe(keyframe);
            if (resumed != null && (at.parentUpdate() > 0 || Replayer.walking(at).canRestore(resumed))) {
                // A branched trace starts nowhere else: its replay says why when the keyframe does not restore.
                return new ReplayStart(at, update, Map.entry(keyframe, resumed), false);
            }
            at.close();
            return fromStart(file, limits, update, resumed != null);
        } catch (IOException | RuntimeException e) {
            at.close();
            throw e;
        }
    }

    private static ReplayStart fromStart(Path file, ReadOptions limits, long from, boolean keyframeNotRestorable)
            throws IOException {
        return new ReplayStart(TraceReader.stream(file, limits), from, null, keyframeNotRestorable);
    }

    /**
     * The update of the last keyframe message before update {@code before}, or 0: only the
     * {@code /keyframes} messages up to it are read, one chunk at a time, and only the last one's
     * log time is kept.
     */
    private static long lastKeyframeBefore(Path file, ReadOptions limits, double deltaT, long before)
            throws IOException {
        try (McapIndexedReader reader = McapIndexedReader.open(file, limits)) {
            MessageCursor cursor = reader.messages(new MessageQuery(Set.of(TraceFormat.KEYFRAMES), 0,
                    TraceFormat.logTime(before, deltaT)));
            long last = 0;
            for (MessageView view = cursor.next(); view != null; view = cursor.next()) {
                last = Math.round(view.message().logTime() / (deltaT * 1e9));
            }
            return last;
        }
    }

    /** A {@code from} outside the trace: the message names the updates it holds (the trace is read to its end for them). */
    private static IllegalArgumentException outside(Path file, ReadOptions limits, long from) throws IOException {
        try (TraceStream whole = TraceReader.stream(file, limits)) {
            return new IllegalArgumentException("--from must be an update from " + whole.firstUpdate() + " to "
                    + whole.finish() + " but was " + from);
        }
    }

    /** The trace as the replay walks it. */
    public TraceStream trace() {
        return trace;
    }

    /** The first update compared. */
    public long from() {
        return from;
    }

    /**
     * Whether a keyframe lies at or before {@link #from()} that cannot be restored, so that the
     * replay re-simulates from update 1 and checks the keyframes on the way.
     */
    public boolean keyframeNotRestorable() {
        return keyframeNotRestorable;
    }

    /** Replays the trace from {@link #from()}, each update let go of once compared ({@link Replayer#walking}). */
    public ReplayResult replay(LongConsumer progress) {
        return Replayer.walking(trace).replay(from, keyframe, progress);
    }

    @Override
    public void close() throws IOException {
        trace.close();
    }
}
