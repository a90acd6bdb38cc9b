package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.NavigableMap;
import java.util.Set;
import java.util.TreeMap;
import spacetow.input.InputFrame;
import spacetow.mcap.McapIndexedReader;
import spacetow.mcap.MessageCursor;
import spacetow.mcap.MessageQuery;
import spacetow.mcap.MessageView;
import spacetow.mcap.Metadata;
import spacetow.mcap.MetadataIndex;
import spacetow.mcap.ReadOptions;

/**
 * Reads a trace file into a {@link Trace}, checking what a replay relies on: the format version,
 * that the embedded level matches its recorded hash, that inputs are contiguous and that every
 * message is well formed. Problems are {@link TraceFormatException}s naming the message and field;
 * a damaged MCAP file raises the MCAP library's exception.
 */
public final class TraceReader {
    private static final Set<String> TOPICS = Set.of(TraceFormat.INPUT, TraceFormat.STATE, TraceFormat.EVENTS,
            TraceFormat.SCENE, TraceFormat.KEYFRAMES);

    private TraceReader() {
    }

    public static Trace read(Path file) throws IOException {
        return read(file, ReadOptions.defaults());
    }

    /** Reads {@code file} within the MCAP reader limits of {@code limits} (chunk size). */
    public static Trace read(Path file, ReadOptions limits) throws IOException {
        try (McapIndexedReader reader = McapIndexedReader.open(file, limits)) {
            Map<String, String> run = metadata(reader, TraceFormat.RUN_METADATA, true);
            Map<String, String> environment = metadata(reader, TraceFormat.ENVIRONMENT_METADATA, false);
            checkVersion(run);
            Parsed parsed = new Parsed(0);
            read(reader, new MessageQuery(TOPICS, 0, MessageQuery.NO_END), parsed);
            return parsed.trace(run, environment);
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
            Map<String, String> environment = metadata(reader, TraceFormat.ENVIRONMENT_METADATA, false);
            checkVersion(run);
            long every = number(run, "keyframe_every");
            long keyframe = every > 0 ? from / every * every : 0;
            if (keyframe < 1) {
                return null;
            }
            double deltaT = ConfigJson.read(TraceJson.parse(required(run, "world_config").getBytes(StandardCharsets.UTF_8),
                    "metadata world_config"), "metadata world_config").deltaT();
            Parsed parsed = new Parsed(keyframe);
            read(reader, new MessageQuery(Set.of(TraceFormat.SCENE), 0, MessageQuery.NO_END), parsed);
            Set<String> rest = new java.util.TreeSet<>(TOPICS);
            rest.remove(TraceFormat.SCENE);
            read(reader, new MessageQuery(rest, TraceFormat.logTime(keyframe, deltaT), MessageQuery.NO_END), parsed);
            return parsed.keyframes.containsKey(keyframe) ? parsed.trace(run, environment) : null;
        }
    }

    private static void read(McapIndexedReader reader, MessageQuery query, Parsed parsed) throws IOException {
        MessageCursor cursor = reader.messages(query);
        for (MessageView view = cursor.next(); view != null; view = cursor.next()) {
            parsed.add(view.channel().topic(), view.message().data());
        }
    }

    private static Map<String, String> metadata(McapIndexedReader reader, String name, boolean required)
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

    private static void checkVersion(Map<String, String> run) {
        String version = run.get("format_version");
        if (!String.valueOf(TraceFormat.VERSION).equals(version)) {
            throw new TraceFormatException("metadata format_version must be " + TraceFormat.VERSION + " but was "
                    + (version == null ? "missing" : "'" + version + "'"));
        }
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

    /** Messages sorted by topic while reading. */
    private static final class Parsed {
        /** How many inputs were not read: the first one read is that of update firstInput + 1. */
        private final int firstInput;
        private JsonNode scene;
        private final List<InputFrame> inputs = new ArrayList<>();
        private final NavigableMap<Long, StateRecord> states = new TreeMap<>();
        private final NavigableMap<Long, List<String>> events = new TreeMap<>();
        private final NavigableMap<Long, JsonNode> keyframes = new TreeMap<>();

        /** @param firstUpdate the first update whose input is read (0 or 1: all of them) */
        Parsed(long firstUpdate) {
            this.firstInput = (int) Math.max(0, firstUpdate - 1);
        }

        void add(String topic, byte[] data) {
            switch (topic) {
                case TraceFormat.SCENE -> scene = TraceJson.parse(data, "/scene message");
                case TraceFormat.INPUT -> input(TraceJson.parse(data, "/input message " + (firstInput + inputs.size() + 1)));
                case TraceFormat.STATE -> state(TraceJson.parse(data, "/state message"));
                case TraceFormat.EVENTS -> {
                    JsonNode node = TraceJson.parse(data, "/events message");
                    long update = TraceJson.integer(node, "update", "/events message");
                    events.computeIfAbsent(update, k -> new ArrayList<>()).add(new String(data, StandardCharsets.UTF_8));
                }
                case TraceFormat.KEYFRAMES -> {
                    JsonNode node = TraceJson.parse(data, "/keyframes message");
                    keyframes.put(TraceJson.integer(node, "update", "/keyframes message"), node);
                }
                default -> {
                }
            }
        }

        private void input(JsonNode node) {
            long expected = firstInput + inputs.size() + 1;
            String where = "/input message " + expected;
            long update = TraceJson.integer(node, "update", where);
            if (update != expected) {
                throw new TraceFormatException(where + ".update must be " + expected + " but was " + update);
            }
            try {
                inputs.add(InputFrame.ofBits((int) TraceJson.integer(node, "bits", where)));
            } catch (IllegalArgumentException e) {
                throw new TraceFormatException(where + ".bits: " + e.getMessage(), e);
            }
        }

        private void state(JsonNode node) {
            long update = TraceJson.integer(node, "update", "/state message");
            String where = "/state message of update " + update;
            long hash = DoubleBits.parse64(TraceJson.text(node, "hash", where), where + ".hash");
            List<BodyRow> rows = new ArrayList<>();
            for (JsonNode b : TraceJson.child(node, "bodies", where)) {
                String at = where + ".bodies[" + rows.size() + "]";
                double[] values = new double[BodyField.values().length];
                for (BodyField field : BodyField.values()) {
                    values[field.ordinal()] = TraceJson.exact(b, field.key(), at);
                }
                rows.add(new BodyRow((int) TraceJson.integer(b, "id", at), TraceJson.text(b, "role", at),
                        TraceJson.text(b, "type", at), values));
            }
            states.put(update, new StateRecord(update, hash, rows));
        }

        Trace trace(Map<String, String> run, Map<String, String> environment) {
            if (scene == null) {
                throw new TraceFormatException("the trace has no /scene message");
            }
            String source = TraceJson.text(scene, "source", "/scene message");
            String sourceFile = TraceJson.text(scene, "sourceFile", "/scene message");
            String recordedHash = required(run, "level_sha256");
            RunInfo info = new RunInfo(required(run, "kind"), sourceFile, source,
                    ConfigJson.read(TraceJson.parse(required(run, "world_config").getBytes(StandardCharsets.UTF_8),
                            "metadata world_config"), "metadata world_config"),
                    number(run, "seed"), required(run, "input_source"), required(run, "input_sha256"));
            if (!info.sourceSha256().equals(recordedHash)) {
                throw new TraceFormatException("the /scene message's level text has SHA-256 " + info.sourceSha256()
                        + " but metadata level_sha256 is " + recordedHash);
            }
            // A complete recording always ends with a state, so inputs past the last state mean the
            // file was cut short (a recovered trace): its last updates' records may be incomplete,
            // and the trace ends at the last update whose state survived.
            List<InputFrame> frames = firstInput == 0 ? inputs : new InputsFrom(firstInput, inputs);
            long updates = states.isEmpty() ? frames.size() : states.lastKey();
            if (updates == 0) {
                throw new TraceFormatException("the trace has no /state or /input messages");
            }
            return new Trace(info, run, environment, frames, states, events, keyframes, updates,
                    (int) number(run, "state_every"), (int) number(run, "keyframe_every"));
        }
    }
}
