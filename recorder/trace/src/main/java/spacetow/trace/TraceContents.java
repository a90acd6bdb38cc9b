package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.NavigableMap;
import java.util.TreeMap;
import spacetow.input.InputFrame;

/**
 * The messages of a trace sorted by topic while reading, in the form both formats read into, so
 * that replay, verify, info, diff and the golden suite see a version-1 and a version-2 trace of
 * one run as the same {@link Trace}: states as rows of exact doubles, events as the JSON text of
 * docs/trace-format.md, keyframes as their JSON objects. {@link TraceTally} reads the same messages
 * keeping only their counts.
 */
class TraceContents {
    /** How many inputs are not read: the first one read is that of update firstInput + 1. */
    private final int firstInput;
    String sourceFile;
    String sourceText;
    private final List<InputFrame> inputs = new ArrayList<>();
    private final NavigableMap<Long, StateRecord> states = new TreeMap<>();
    private final NavigableMap<Long, List<String>> events = new TreeMap<>();
    private final NavigableMap<Long, JsonNode> keyframes = new TreeMap<>();
    private final NavigableMap<Long, List<ContactRecord>> contacts = new TreeMap<>();

    /** @param firstUpdate the first update whose input is read (0 or 1: all of them) */
    TraceContents(long firstUpdate) {
        this.firstInput = (int) Math.max(0, firstUpdate - 1);
    }

    /** The input of the next update; {@code where} names the message for errors. */
    void input(long update, long bits, String where) {
        long expected = inputCount() + 1;
        if (update != expected) {
            throw new TraceFormatException(where + ".update must be " + expected + " but was " + update);
        }
        InputFrame frame;
        try {
            frame = InputFrame.ofBits((int) bits);
        } catch (IllegalArgumentException e) {
            throw new TraceFormatException(where + ".bits: " + e.getMessage(), e);
        }
        keep(frame);
    }

    /** Keeps the input of the next update, checked. */
    void keep(InputFrame frame) {
        inputs.add(frame);
    }

    /** The updates whose inputs are read or skipped so far. */
    int inputCount() {
        return firstInput + inputs.size();
    }

    /** How many inputs are not read (those of updates up to the first one read). */
    final int skippedInputs() {
        return firstInput;
    }

    void state(StateRecord state) {
        states.put(state.update(), state);
    }

    void event(long update, String json) {
        events.computeIfAbsent(update, k -> new ArrayList<>()).add(json);
    }

    void keyframe(long update, JsonNode keyframe) {
        keyframes.put(update, keyframe);
    }

    void contacts(long update, List<ContactRecord> points) {
        contacts.put(update, points);
    }

    /** The events read so far, by update. */
    NavigableMap<Long, List<String>> events() {
        return events;
    }

    boolean hasKeyframe(long update) {
        return keyframes.containsKey(update);
    }

    /** The parent of a branched trace, from its metadata, or null. */
    static Parent parent(Map<String, String> run) {
        if (!run.containsKey(TraceFormat.PARENT_UPDATE)) {
            return null;
        }
        long update = TraceReader.number(run, TraceFormat.PARENT_UPDATE);
        if (update < 1) {
            throw new TraceFormatException("metadata " + TraceFormat.RUN_METADATA + "." + TraceFormat.PARENT_UPDATE
                    + " must be >= 1 but was " + update);
        }
        String hash = run.get(TraceFormat.PARENT_STATE_HASH);
        return new Parent(TraceReader.required(run, TraceFormat.PARENT_FILE),
                TraceReader.required(run, TraceFormat.PARENT_SHA256), update,
                hash == null ? 0 : DoubleBits.parse64(hash, "metadata " + TraceFormat.RUN_METADATA + "."
                        + TraceFormat.PARENT_STATE_HASH));
    }

    Trace trace(Map<String, String> run, Map<String, String> environment) {
        RunInfo info = runInfo(run);
        if (lastUpdate() == 0) {
            throw new TraceFormatException("the trace has no /state or /input messages");
        }
        return trace(info, run, environment, (int) TraceReader.number(run, "state_every"),
                (int) TraceReader.number(run, "keyframe_every"));
    }

    /** The messages read as a range of the run {@code header} describes ({@link TraceRanges#read}), or null when they hold no input or state. */
    Trace range(TraceHeader header) {
        if (inputs.isEmpty() && states.isEmpty()) {
            return null;
        }
        return trace(header.run(), header.runMetadata(), header.environment(), header.stateEvery(),
                header.keyframeEvery());
    }

    private Trace trace(RunInfo info, Map<String, String> run, Map<String, String> environment, int stateEvery,
            int keyframeEvery) {
        List<InputFrame> frames = firstInput == 0 ? inputs : new InputsFrom(firstInput, inputs);
        return new Trace(info, run, environment, frames, states, events, keyframes, lastUpdate(), stateEvery,
                keyframeEvery, contacts);
    }

    /**
     * The last update of what was read: its last state, or its last input when it holds no state. A
     * complete recording always ends with a state, so inputs past the last state mean the file was
     * cut short (a recovered trace): its last updates' records may be incomplete, and the trace
     * ends at the last update whose state survived.
     */
    private long lastUpdate() {
        return states.isEmpty() ? firstInput + inputs.size() : states.lastKey();
    }

    /** What the trace was recorded from, its source text checked against the metadata's hash. */
    final RunInfo runInfo(Map<String, String> run) {
        if (sourceText == null) {
            throw new TraceFormatException("the trace has no /scene message");
        }
        String recordedHash = TraceReader.required(run, "level_sha256");
        RunInfo info = new RunInfo(TraceReader.required(run, "kind"), sourceFile, sourceText,
                ConfigJson.read(TraceJson.parse(TraceReader.required(run, "world_config").getBytes(StandardCharsets.UTF_8),
                        "metadata world_config"), "metadata world_config"),
                TraceReader.number(run, "seed"), TraceReader.required(run, "input_source"),
                TraceReader.required(run, "input_sha256"), parent(run));
        if (!info.sourceSha256().equals(recordedHash)) {
            throw new TraceFormatException("the /scene message's level text has SHA-256 " + info.sourceSha256()
                    + " but metadata level_sha256 is " + recordedHash);
        }
        return info;
    }
}
