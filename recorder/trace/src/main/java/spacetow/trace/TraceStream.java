package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.Closeable;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import spacetow.input.InputFrame;
import spacetow.mcap.McapIndexedReader;
import spacetow.mcap.MessageCursor;
import spacetow.mcap.MessageQuery;
import spacetow.mcap.MessageView;
import spacetow.mcap.Statistics;

/**
 * A trace file walked update by update ({@link TraceUpdates}) while its messages are read one
 * chunk at a time ({@link MessageCursor}): only the chunk being read and the updates not yet
 * released are held, so a replay or a diff takes the memory of a chunk and a window, not of the
 * trace. Every message is decoded and checked as {@link TraceReader#read} checks it.
 *
 * <p>An update is given out once it is complete and the run is known to last to it: a message of
 * a later log time has been read (all of an update's messages share its log time), and a state of
 * that update or a later one has been read (a trace ends at its last state), or the file has ended.
 * So the window is the updates from the last one released to the next recorded state: about
 * {@code state_every} updates.
 *
 * <p>A file that cannot be read part-way, or a malformed message met on the way, raises a
 * {@link ReadFailure} naming the file, around the MCAP library's exception or the
 * {@link TraceFormatException}: two traces walked side by side each name their own.
 */
public final class TraceStream implements TraceUpdates, Closeable {
    private final Path file;
    private final McapIndexedReader reader;
    private final MessageCursor cursor;
    private final TraceMessages messages;
    private final TraceWindow window;
    private final RunInfo run;
    private final Map<String, String> runMetadata;
    private final Map<String, String> environment;
    private final double deltaT;
    private final long expectedUpdates;
    private boolean sceneRead;
    /** The log time of the last message read (unsigned), once one has been. */
    private long lastLogTime;
    private boolean readAny;
    private boolean ended;
    private long updates = -1;

    /** @param keyframe the update of the keyframe the walk starts at, or 0 for the start of the trace */
    private TraceStream(Path file, McapIndexedReader reader, Map<String, String> runMetadata,
            Map<String, String> environment, long keyframe) throws IOException {
        this.file = file;
        this.reader = reader;
        this.runMetadata = runMetadata;
        this.environment = environment;
        int version = TraceReader.version(runMetadata);
        // A branched trace's inputs start after its parent's update.
        Parent parent = TraceContents.parent(runMetadata);
        long start = parent == null ? 0 : parent.update() + 1;
        this.window = new TraceWindow(keyframe == 0 ? start : Math.max(keyframe, start));
        this.messages = TraceMessages.of(reader, version, window);
        if (keyframe == 0) {
            this.cursor = reader.messages(new MessageQuery(TraceReader.TOPICS, 0, MessageQuery.NO_END));
            // The /scene message comes first (log time 0): what the run is built from is known before any update.
            while (!ended && !sceneRead) {
                next();
            }
        } else {
            // The scene is the one message before the keyframe that is needed: only the chunks
            // holding log time 0 are read for it, then the walk seeks to the keyframe's chunk.
            messages.read(reader, new MessageQuery(Set.of(TraceFormat.SCENE), 0, 1));
            Set<String> rest = new TreeSet<>(TraceReader.TOPICS);
            rest.remove(TraceFormat.SCENE);
            this.cursor = reader.messages(new MessageQuery(rest, TraceFormat.logTime(keyframe, TraceReader.deltaT(runMetadata)),
                    MessageQuery.NO_END));
        }
        messages.finish(reader);
        this.run = window.runInfo(runMetadata);
        TraceReader.number(runMetadata, "keyframe_every");
        stateEvery();
        this.deltaT = run.config().deltaT();
        Statistics statistics = reader.statistics();
        this.expectedUpdates = statistics == null ? 0 : Math.round(statistics.messageEndTime() / (deltaT * 1e9));
    }

    /**
     * The trace of an open reader walked from the keyframe of update {@code keyframe} (0: from its
     * start), reading through the file's indexes only the chunks from that keyframe's on (and the
     * scene's); the stream closes the reader. The first update it holds is the keyframe's: whether
     * the keyframe is there is for the caller to ask ({@link #keyframe}). A file without indexes
     * is scanned once on opening ({@link McapIndexedReader}) and then read the same way.
     */
    static TraceStream openAt(Path file, McapIndexedReader reader, long keyframe) throws IOException {
        return new TraceStream(file, reader, TraceReader.metadata(reader, TraceFormat.RUN_METADATA, true),
                TraceReader.metadata(reader, TraceFormat.ENVIRONMENT_METADATA, false), keyframe);
    }

    @Override
    public RunInfo run() {
        return run;
    }

    @Override
    public Map<String, String> runMetadata() {
        return runMetadata;
    }

    /** The environment metadata record (where it was recorded), keys sorted. */
    public Map<String, String> environment() {
        return environment;
    }

    /** {@code state_every} of the run metadata. */
    public int stateEvery() {
        return (int) TraceReader.number(runMetadata, "state_every");
    }

    /** {@code keyframe_every} of the run metadata. */
    public int keyframeEvery() {
        return (int) TraceReader.number(runMetadata, "keyframe_every");
    }

    @Override
    public boolean has(long update) {
        long time = TraceFormat.logTime(update, deltaT);
        while (!ended && (!readAny || Long.compareUnsigned(lastLogTime, time) <= 0 || window.lastState() < update)) {
            readNext();
        }
        return !ended || update <= countUpdates();
    }

    private void readNext() {
        try {
            next();
        } catch (IOException e) {
            throw new ReadFailure(file, e);
        } catch (TraceFormatException e) {
            throw new ReadFailure(file, e);
        }
    }

    private void next() throws IOException {
        MessageView view = cursor.next();
        if (view == null) {
            ended = true;
            return;
        }
        lastLogTime = view.message().logTime();
        readAny = true;
        sceneRead |= view.channel().topic().equals(TraceFormat.SCENE);
        messages.add(view);
    }

    /** The run's length, once the file has ended. */
    private long countUpdates() {
        if (updates >= 0) {
            return updates;
        }
        long last = window.lastState();
        updates = last < 0 ? window.inputCount() : last;
        if (updates == 0) {
            throw new ReadFailure(file, new TraceFormatException("the trace has no /state or /input messages"));
        }
        return updates;
    }

    @Override
    public InputFrame input(long update) {
        return window.input(update);
    }

    @Override
    public StateRecord state(long update) {
        return window.heldState(update);
    }

    @Override
    public List<String> events(long update) {
        return window.heldEvents(update);
    }

    @Override
    public JsonNode keyframe(long update) {
        return window.heldKeyframe(update);
    }

    @Override
    public Map.Entry<Long, JsonNode> keyframeAtOrBefore(long update) {
        return window.keyframeAtOrBefore(update);
    }

    @Override
    public List<ContactRecord> contacts(long update) {
        return window.heldContacts(update);
    }

    @Override
    public void release(long update) {
        window.release(update);
    }

    @Override
    public long finish() {
        while (!ended) {
            readNext();
            // Every update before the last state read is part of the run and no longer asked for
            // (more messages of the last state's update may follow it: a format-1 keyframe does).
            window.release(window.lastState() - 1);
        }
        return countUpdates();
    }

    @Override
    public long updates() {
        if (!ended) {
            throw new IllegalStateException("the number of updates is known once the trace is read to its end");
        }
        return countUpdates();
    }

    @Override
    public long lastHeld() {
        return Math.max(updates(), window.lastNamed());
    }

    @Override
    public long inputsPastEnd() {
        return Math.max(0, window.inputCount() - updates());
    }

    @Override
    public long expectedUpdates() {
        return ended ? countUpdates() : expectedUpdates;
    }

    @Override
    public void close() throws IOException {
        reader.close();
    }

    /** A trace that could not be read further while it was walked: the file, and why (the cause). */
    public static final class ReadFailure extends RuntimeException {
        private static final long serialVersionUID = 1L;
        private final transient Path file;

        ReadFailure(Path file, Exception cause) {
            super(file + ": " + cause.getMessage(), cause);
            this.file = file;
        }

        public Path file() {
            return file;
        }

        /** Throws the cause: an {@link IOException} (the MCAP library's) or a {@link TraceFormatException}. */
        public void rethrowCause() throws IOException {
            if (getCause() instanceof IOException io) {
                throw io;
            }
            throw (RuntimeException) getCause();
        }
    }
}
