package spacetow.trace;

import com.fasterxml.jackson.core.JsonGenerator;
import crappy.dynamics.BodyType;
import crappy.world.BodySnapshot;
import crappy.world.StateHash;
import crappy.world.WorldSnapshot;
import crappy.world.WorldState;
import java.io.IOException;
import java.io.OutputStream;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.TreeMap;
import spacetow.game.GameEvent;
import spacetow.game.SessionState;
import spacetow.input.InputFrame;
import spacetow.mcap.Channel;
import spacetow.mcap.Header;
import spacetow.mcap.McapWriter;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.Message;
import spacetow.mcap.Metadata;
import spacetow.mcap.Schema;

/**
 * Writes one trace of format version 1 (JSON messages; docs/trace-format.md) to a stream: Header, the two metadata records, every
 * schema and channel, then messages update by update. Reads only what it is given; nothing here
 * touches the simulation.
 *
 * <p>Flush cadence: after each update, once {@link RecordingOptions#chunkBytes()} of records are
 * waiting or {@link #FLUSH_SIMULATED_SECONDS} of simulated time have passed, the open chunk
 * is written and the stream flushed, so a recorder killed at any moment leaves every earlier chunk
 * complete in the file.
 */
final class JsonTraceWriter implements TraceOutput {
    /** Format 1's flush cadence in simulated time, as it always was. */
    static final double FLUSH_SIMULATED_SECONDS = 10.0;
    private final McapWriter mcap;
    private final RecordingOptions options;
    private final double deltaT;
    private final TraceJson.Buffer json = new TraceJson.Buffer();
    private final Map<TraceChannel, Long> sequences = new EnumMap<>(TraceChannel.class);
    private final FoxgloveView foxglove = new FoxgloveView();
    private long bytesSinceFlush;
    private long lastFlushUpdate;

    JsonTraceWriter(OutputStream out, RecordingOptions options, RunInfo run) throws IOException {
        this.options = options;
        this.deltaT = run.config().deltaT();
        // The library's own chunk limit sits above ours so that chunks close on our cadence, flushed.
        McapWriterOptions mcapOptions = McapWriterOptions.builder()
                .compression(options.compression(), options.compressionLevel())
                .chunkSize(2 * options.chunkBytes())
                .build();
        mcap = new McapWriter(out, mcapOptions);
        mcap.writeHeader(new Header(TraceFormat.PROFILE, TraceFormat.LIBRARY));
        mcap.writeMetadata(new Metadata(TraceFormat.RUN_METADATA, runMetadata(run, options, TraceFormat.VERSION_1)));
        mcap.writeMetadata(new Metadata(TraceFormat.ENVIRONMENT_METADATA, environment()));
        for (TraceChannel channel : TraceChannel.values()) {
            if (!channel.writtenWith(options)) {
                continue;
            }
            mcap.writeSchema(new Schema(channel.id, channel.schemaName, "jsonschema",
                    TraceSchemas.bytes(channel)));
            mcap.writeChannel(new Channel(channel.id, channel.id, channel.topic, "json", Map.of()));
        }
    }

    static Map<String, String> runMetadata(RunInfo run, RecordingOptions options, int formatVersion) {
        Map<String, String> m = new TreeMap<>();
        m.put("format_version", Integer.toString(formatVersion));
        m.put("engine_version", Versions.engine());
        m.put(TraceFormat.HASH_VERSION, Integer.toString(StateHash.DEFINITION));
        m.put("kind", run.kind());
        m.put("level_id", run.sourceId());
        m.put("level_file", run.sourceFile());
        m.put("level_sha256", run.sourceSha256());
        m.put("world_config", ConfigJson.text(run.config()));
        m.put("seed", Long.toString(run.seed()));
        m.put("input_source", run.inputSource());
        m.put("input_sha256", run.inputSha256());
        m.put("state_every", Integer.toString(options.stateEvery()));
        m.put("keyframe_every", Integer.toString(options.keyframeEvery()));
        // Only when used, so that other traces keep the metadata they always had.
        if (run.parent() != null) {
            m.put(TraceFormat.PARENT_FILE, run.parent().file());
            m.put(TraceFormat.PARENT_SHA256, run.parent().sha256());
            m.put(TraceFormat.PARENT_UPDATE, Long.toString(run.parent().update()));
            m.put(TraceFormat.PARENT_STATE_HASH, DoubleBits.hex64(run.parent().stateHash()));
        }
        if (options.contacts()) {
            m.put("contacts", "true");
        }
        return m;
    }

    /** Facts about the recording machine; never compared, so traces from any JDK match. */
    static Map<String, String> environment() {
        Map<String, String> m = new LinkedHashMap<>();
        for (String key : List.of("java.version", "java.vendor", "java.vm.name", "os.name", "os.arch")) {
            m.put(key.replace('.', '_'), System.getProperty(key, ""));
        }
        return m;
    }

    long logTime(long update) {
        return TraceFormat.logTime(update, deltaT);
    }

    /** The {@code /scene} message (log time 0) and, with Foxglove on, the level's static outline. */
    @Override
    public void writeScene(RunInfo run, WorldSnapshot first, Simulation simulation) throws IOException {
        write(TraceChannel.SCENE, 0, g -> {
            g.writeStartObject();
            g.writeStringField("kind", run.kind());
            g.writeStringField("id", run.sourceId());
            g.writeStringField("sourceFile", run.sourceFile());
            g.writeStringField("sourceSha256", run.sourceSha256());
            g.writeStringField("source", run.sourceText());
            g.writeArrayFieldStart("bodies");
            for (BodySnapshot b : first.bodies()) {
                g.writeStartObject();
                g.writeNumberField("id", b.id());
                g.writeStringField("role", simulation.role(b.id(), b.tags()));
                g.writeStringField("type", typeName(b.type()));
                TraceJson.exact(g, "x", b.x());
                TraceJson.exact(g, "y", b.y());
                TraceJson.exact(g, "angle", b.angle());
                g.writeFieldName("shape");
                ShapeJson.write(g, b.shape());
                g.writeEndObject();
            }
            g.writeEndArray();
            g.writeEndObject();
        });
        if (options.foxglove()) {
            write(TraceChannel.FOXGLOVE_SCENE, 0, g -> FoxgloveView.writeStatic(g, 0, first.bodies()));
        }
    }

    @Override
    public void writeInput(long update, InputFrame frame) throws IOException {
        write(TraceChannel.INPUT, logTime(update), g -> {
            g.writeStartObject();
            g.writeNumberField("update", update);
            g.writeNumberField("bits", frame.bits());
            g.writeBooleanField("left", frame.left());
            g.writeBooleanField("right", frame.right());
            g.writeBooleanField("thrust", frame.thrust());
            g.writeBooleanField("tow", frame.tow());
            g.writeBooleanField("other", frame.other());
            g.writeEndObject();
        });
    }

    @Override
    public void writeEvent(long update, GameEvent event) throws IOException {
        write(TraceChannel.EVENTS, logTime(update), g -> EventJson.write(g, update, event));
        if (options.foxglove()) {
            write(TraceChannel.FOXGLOVE_LOG, logTime(update), g -> FoxgloveView.writeLog(g, logTime(update), update, event));
        }
    }

    /** The {@code /state} message: every dynamic and kinematic body of {@code snapshot}, in id order. */
    @Override
    public void writeState(long update, WorldSnapshot snapshot, long hash, Simulation simulation) throws IOException {
        write(TraceChannel.STATE, logTime(update), g -> {
            g.writeStartObject();
            g.writeNumberField("update", update);
            TraceJson.exact(g, "time", snapshot.time());
            g.writeStringField("hash", DoubleBits.hex64(hash));
            g.writeArrayFieldStart("bodies");
            for (BodySnapshot b : snapshot.bodies()) {
                if (b.type() == BodyType.STATIC) {
                    continue;
                }
                g.writeStartObject();
                g.writeNumberField("id", b.id());
                g.writeStringField("role", simulation.role(b.id(), b.tags()));
                g.writeStringField("type", typeName(b.type()));
                for (BodyField field : BodyField.values()) {
                    TraceJson.exact(g, field.key(), field.of(b));
                }
                g.writeEndObject();
            }
            g.writeEndArray();
            g.writeEndObject();
        });
        if (options.foxglove()) {
            write(TraceChannel.FOXGLOVE_SCENE, logTime(update),
                    g -> foxglove.writeMoving(g, logTime(update), snapshot, simulation));
        }
    }

    /** Format 1 has no contacts channel, and {@link RecordingOptions} refuses contacts with format 1. */
    @Override
    public void writeContacts(long update, Simulation simulation) {
        throw new IllegalStateException("format 1 traces have no " + TraceFormat.CONTACTS + " channel");
    }

    /** A {@code /keyframes} message: the engine state and, for a game, the session's own state. */
    @Override
    public void writeKeyframe(long update, WorldState state, Optional<SessionState> session) throws IOException {
        write(TraceChannel.KEYFRAMES, logTime(update), g -> {
            g.writeStartObject();
            g.writeNumberField("update", update);
            g.writeStringField("hash", DoubleBits.hex64(state.stateHash()));
            g.writeFieldName("world");
            KeyframeCodec.write(g, state);
            if (session.isPresent()) {
                g.writeFieldName("session");
                SessionCodec.write(g, session.get());
            }
            g.writeEndObject();
        });
    }

    /** End of an update's messages: flushes a chunk when the cadence says so. */
    @Override
    public void endUpdate(long update) throws IOException {
        double sinceFlush = (update - lastFlushUpdate) * deltaT;
        if (bytesSinceFlush >= options.chunkBytes() || sinceFlush >= FLUSH_SIMULATED_SECONDS) {
            mcap.flush();
            bytesSinceFlush = 0;
            lastFlushUpdate = update;
        }
    }

    /** Completes the file: last chunk, summary, footer. */
    @Override
    public void finish() throws IOException {
        mcap.finish();
    }

    @Override
    public void close() throws IOException {
        mcap.close();
    }

    private void write(TraceChannel channel, long logTime, TraceJson.Body body) throws IOException {
        byte[] data = json.write(body);
        long sequence = sequences.merge(channel, 1L, Long::sum);
        mcap.writeMessage(new Message(channel.id, sequence, logTime, logTime, data));
        // Record overhead: opcode, length, channel, sequence, two times.
        bytesSinceFlush += data.length + 31;
    }

    static String typeName(BodyType type) {
        return type.name().toLowerCase(java.util.Locale.ROOT);
    }
}
