package spacetow.trace;

import crappy.dynamics.BodyType;
import crappy.dynamics.ContactPoints;
import crappy.world.BodyStates;
import crappy.world.WorldSnapshot;
import crappy.world.WorldState;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.EnumSet;
import java.util.Map;
import java.util.Optional;
import spacetow.game.GameEvent;
import spacetow.game.SessionState;
import spacetow.input.InputFrame;
import spacetow.mcap.Attachment;
import spacetow.mcap.Channel;
import spacetow.mcap.Header;
import spacetow.mcap.McapWriter;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.Metadata;
import spacetow.mcap.Schema;

/**
 * Writes one trace of format version 2 (Protobuf messages; docs/trace-format.md).
 *
 * <p>Crash safety: the file is created, and the Header, both metadata records, every schema and
 * channel and the level or scene file (an attachment, its bytes unchanged) are written and flushed
 * by the writer thread of a {@link BackgroundMcapWriter} while the caller builds its simulation,
 * and {@link #awaitOpened} returns once they are in the file, before the first update is
 * simulated. After that the messages go to that writer, which closes chunks by size and within
 * {@link RecordingOptions#flushSeconds()} of wall time, and once the footer is written completes
 * the file through the {@code completion} it was given (a recording's {@link TraceCommit}: the
 * sync, then the rename).
 *
 * <p>The messages of every update ({@code /input}, {@code /state}, {@code /events},
 * {@code /contacts}, and Foxglove's scene, contact arrows, transforms and log) are encoded by
 * hand into one reused {@link ProtoBuffer} with the field numbers the generated classes take from
 * the {@code .proto} files, straight from the reused read-out of the world's state (no snapshot),
 * and copied from it into the writer's ring, allocating nothing; so are keyframes
 * ({@link KeyframeProto}), whose builders cost about as much as all of a short run's states, and
 * the scene ({@link SceneProto}), from the read-out of update 1 that its {@code /state} shares.
 */
final class ProtobufTraceWriter implements TraceOutput {
    static final String SOURCE_MEDIA_TYPE = "application/json";

    private final RecordingOptions options;
    private final double deltaT;
    private final BackgroundMcapWriter out;
    /** The channels this recording writes, in id order (an enum set iterates in declaration order). */
    private final EnumSet<TraceChannel> channels = EnumSet.noneOf(TraceChannel.class);
    /** Each channel's last message sequence, by ordinal: an array index per message, not a map look-up. */
    private final long[] sequences = new long[TraceChannel.values().length];
    private final ProtoBuffer buffer = new ProtoBuffer();
    private final EventProto.Encoder events = new EventProto.Encoder(buffer);
    private final EventDescription logDescription = new EventDescription();
    private final RoleBytes roles = new RoleBytes();
    private final BodyStates bodies = new BodyStates();
    /** The read-out of each update's contact points, shared by {@code /contacts} and their arrows. */
    private final ContactPoints contacts = new ContactPoints();
    /** The update whose log time {@link #time} is (-1: none yet). */
    private long timeUpdate = -1;
    private long time;
    /** The update {@link #bodies} were read for (-1: none yet). */
    private long bodiesUpdate = -1;
    private final FoxgloveScene foxgloveScene = new FoxgloveScene();
    /** The bodies' rotations (by id), shared by the scene and the transforms of an update. */
    private final Rotations bodyRotations = new Rotations();
    /** The contact arrows' rotations, by the point's index in its update. */
    private final Rotations normalRotations = new Rotations();
    /** Reused for the update number of the contact arrows' metadata. */
    private final StringBuilder updateText = new StringBuilder();

    ProtobufTraceWriter(Target target, RecordingOptions options, RunInfo run, BackgroundMcapWriter.Completion completion) {
        this.options = options;
        this.deltaT = run.config().deltaT();
        for (TraceChannel channel : TraceChannel.values()) {
            if (channel.writtenWith(options)) {
                channels.add(channel);
            }
        }
        out = new BackgroundMcapWriter(Math.round(options.flushSeconds() * 1e9), () -> open(target, run), completion);
    }

    /**
     * On the writer thread: the stream opened (creating the file) and the file's writer on it, with
     * the records before any message. The attachment closes the chunk of schemas and channels,
     * whose compression thus stays off the simulating thread too.
     */
    private McapWriter open(Target target, RunInfo run) throws IOException {
        McapWriter mcap = new McapWriter(target.open(), McapWriterOptions.builder()
                .compression(options.compression(), options.compressionLevel())
                .chunkSize(options.chunkBytes())
                .messageIndexes(options.indexed())
                .chunkIndexes(options.indexed())
                .build());
        mcap.writeHeader(new Header(TraceFormat.PROFILE, TraceFormat.LIBRARY));
        mcap.writeMetadata(new Metadata(TraceFormat.RUN_METADATA,
                JsonTraceWriter.runMetadata(run, options, TraceFormat.VERSION)));
        mcap.writeMetadata(new Metadata(TraceFormat.ENVIRONMENT_METADATA, JsonTraceWriter.environment()));
        for (TraceChannel channel : channels) {
            mcap.writeSchema(new Schema(channel.id, channel.schemaName, "protobuf", TraceDescriptors.schemaData(channel)));
            mcap.writeChannel(new Channel(channel.id, channel.id, channel.topic, "protobuf", Map.of()));
        }
        mcap.writeAttachment(new Attachment(0, 0, run.sourceFile(), SOURCE_MEDIA_TYPE,
                run.sourceText().getBytes(StandardCharsets.UTF_8)));
        return mcap;
    }

    @Override
    public void awaitOpened() throws IOException {
        out.awaitOpened();
    }

    /** The log time of {@code update}, computed once per update though every message of the update asks for it. */
    private long logTime(long update) {
        if (update != timeUpdate) {
            time = TraceFormat.logTime(update, deltaT);
            timeUpdate = update;
        }
        return time;
    }

    /** For a snapshot taken elsewhere (a branch's start, a live recording's): copied into the reused read-out first. */
    @Override
    public void writeScene(RunInfo run, WorldSnapshot first, Simulation simulation) throws IOException {
        bodies.copy(first);
        bodiesUpdate = -1;
        writeSceneOfBodies(run, simulation);
    }

    /** Reads the simulation's bodies into the reused read-out (which the update's {@code /state} then shares). */
    @Override
    public void writeScene(RunInfo run, long update, Simulation simulation) throws IOException {
        readBodies(update, simulation);
        writeSceneOfBodies(run, simulation);
    }

    /** {@code /scene} and, with Foxglove on, the level's outline, from {@link #bodies}. */
    private void writeSceneOfBodies(RunInfo run, Simulation simulation) throws IOException {
        SceneProto.encode(run, bodies, roles, simulation, buffer);
        writeBuffer(TraceChannel.SCENE, 0);
        if (options.foxglove()) {
            FoxgloveProto.level(bodies, buffer);
            writeBuffer(TraceChannel.FOXGLOVE_LEVEL, 0);
        }
    }

    @Override
    public void writeInput(long update, InputFrame frame) throws IOException {
        InputProto.encode(update, frame, buffer);
        writeBuffer(TraceChannel.INPUT, logTime(update));
    }

    @Override
    public void writeEvent(long update, GameEvent event) throws IOException {
        EventProto.encode(update, event, events);
        writeBuffer(TraceChannel.EVENTS, logTime(update));
        if (options.foxglove()) {
            FoxgloveProto.log(logTime(update), update, event, buffer, logDescription);
            writeBuffer(TraceChannel.FOXGLOVE_LOG, logTime(update));
        }
    }

    /** For a snapshot taken elsewhere (a live recording's): copied into the reused read-out first. */
    @Override
    public void writeState(long update, WorldSnapshot snapshot, long hash, Simulation simulation) throws IOException {
        bodies.copy(snapshot);
        bodiesUpdate = update;
        writeStateOfBodies(update, hash, simulation);
    }

    /** Reads the simulation's bodies into the reused read-out, without building a snapshot. */
    @Override
    public void writeState(long update, long hash, Simulation simulation) throws IOException {
        readBodies(update, simulation);
        writeStateOfBodies(update, hash, simulation);
    }

    /** {@code /state} from {@link #bodies}, then Foxglove's scene and transforms from them if they are on. */
    private void writeStateOfBodies(long update, long hash, Simulation simulation) throws IOException {
        StateProto.encode(update, hash, bodies, roles, simulation, buffer);
        long time = logTime(update);
        writeBuffer(TraceChannel.STATE, time);
        if (options.foxglove()) {
            foxgloveScene.moving(time, bodies, roles, simulation, bodyRotations, buffer);
            writeBuffer(TraceChannel.FOXGLOVE_SCENE, time);
            FoxgloveProto.transforms(time, bodies, roles, simulation, bodyRotations, buffer);
            writeBuffer(TraceChannel.FOXGLOVE_TRANSFORMS, time);
        }
    }

    /** Reads the simulation's bodies into {@link #bodies} unless they were read for this update already. */
    private void readBodies(long update, Simulation simulation) {
        if (bodiesUpdate != update) {
            simulation.readBodies(bodies);
            bodiesUpdate = update;
        }
    }

    static int typeNumber(BodyType type) {
        return switch (type) {
            case STATIC -> spacetow.trace.proto.BodyType.STATIC_VALUE;
            case DYNAMIC -> spacetow.trace.proto.BodyType.DYNAMIC_VALUE;
            case KINEMATIC -> spacetow.trace.proto.BodyType.KINEMATIC_VALUE;
        };
    }

    @Override
    public void writeContacts(long update, Simulation simulation) throws IOException {
        long time = logTime(update);
        readBodies(update, simulation);
        simulation.readContactPoints(contacts);
        ContactProto.encode(update, contacts, bodies, roles, simulation, buffer);
        writeBuffer(TraceChannel.CONTACTS, time);
        if (options.foxglove()) {
            FoxgloveContacts.arrows(time, update, contacts, normalRotations, buffer, updateText);
            writeBuffer(TraceChannel.FOXGLOVE_CONTACTS, time);
        }
    }

    @Override
    public void writeKeyframe(long update, WorldState state, Optional<SessionState> session) throws IOException {
        KeyframeProto.encode(update, state, session, buffer);
        writeBuffer(TraceChannel.KEYFRAMES, logTime(update));
    }

    @Override
    public void endUpdate(long update) {
        // Chunks close by size in the MCAP writer and by wall time in the background writer.
    }

    @Override
    public void finish() throws IOException {
        out.finish();
    }

    @Override
    public void close() throws IOException {
        out.close();
    }

    /** The message encoded in {@link #buffer}, copied out by the hand-over. */
    private void writeBuffer(TraceChannel channel, long logTime) throws IOException {
        out.write(channel.id, ++sequences[channel.ordinal()], logTime, buffer.array(), buffer.size());
    }
}
