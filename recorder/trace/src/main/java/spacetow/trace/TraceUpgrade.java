package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import crappy.world.StateHash;
import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import spacetow.files.OutputFile;
import spacetow.mcap.Attachment;
import spacetow.mcap.Channel;
import spacetow.mcap.McapIndexedReader;
import spacetow.mcap.McapWriter;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.Message;
import spacetow.mcap.MessageCursor;
import spacetow.mcap.MessageQuery;
import spacetow.mcap.MessageView;
import spacetow.mcap.Metadata;
import spacetow.mcap.MetadataIndex;
import spacetow.mcap.ReadOptions;
import spacetow.mcap.Schema;

/**
 * Converts a format-1 trace to format 2 message by message, without simulating: every message
 * keeps its channel, sequence number and log time, every double its bits, and the level or scene
 * text becomes the attachment. The run and environment metadata are copied, with
 * {@code format_version} 2. Version 1's Foxglove channels are left out (they are only for viewing;
 * re-record with {@code --foxglove} for the version-2 ones).
 *
 * <p>A trace whose hashes are not of this engine's state-hash definition (its {@code hash_version}
 * is another, or absent) is re-simulated first: when every recorded state matches by its bits,
 * the upgraded trace carries the re-simulation's hashes in {@code /state} and the keyframes and
 * this engine's {@code hash_version}; when it does not, the hashes and the key are kept as they
 * were and the result says why. A format-2 trace goes through the same check: its records are
 * copied as they are, and only its hashes and {@code hash_version} change when they are recomputed.
 * The re-simulation's hashes wait for the conversion in a scratch file beside the output, not in
 * memory, so that no trace, however many updates it has, decides how much memory an upgrade takes.
 */
public final class TraceUpgrade {
    private static final Set<String> TOPICS = Set.of(TraceFormat.INPUT, TraceFormat.STATE, TraceFormat.EVENTS,
            TraceFormat.SCENE, TraceFormat.KEYFRAMES);

    private TraceUpgrade() {
    }

    /**
     * What an upgrade wrote.
     *
     * @param hashes one line on the state hashes: recomputed, already of this definition, or kept
     *     and why
     * @param fromVersion the format version of the trace read (2: only its hashes could change)
     */
    public record Result(long messages, Path file, String hashes, int fromVersion) {
    }

    /**
     * Writes the format-2 form of {@code in} to {@code out}, replacing it; as
     * {@link #upgrade(Path, ReadOptions, OutputFile)} with {@code out} claimed here and the default
     * read limits.
     */
    public static Result upgrade(Path in, Path out) throws IOException {
        try (OutputFile file = OutputFile.claim(out, true, List.of(in))) {
            return upgrade(in, ReadOptions.defaults(), file);
        }
    }

    /**
     * Writes the format-2 form of {@code in} to the claimed {@code out} (through its unique
     * {@code .partial} file, renamed when complete). {@code in} must be a readable trace; one of
     * format 2 is copied record by record, its hashes replaced when they are recomputed
     * ({@link ProtobufRehash}). It is read and checked to its end first, within the MCAP reader limits of {@code limits}, so
     * a bad one leaves nothing behind; both passes read it one chunk at a time. When the hashes are
     * recomputed, the first pass writes each update's new hash to a scratch file beside the output
     * ({@link OutputFile#scratch}, removed when {@code out} is closed) and the second reads them
     * back in update order ({@link SpilledHashes}), so the memory taken is that of a chunk and a
     * block of hashes whatever the number of updates.
     */
    public static Result upgrade(Path in, ReadOptions limits, OutputFile out) throws IOException {
        SpilledHashes spill = null;
        try {
            SpilledHashes hashes = null;
            String note = "hashes of state-hash definition " + StateHash.DEFINITION + ", as recorded";
            int version;
            // The first pass checks the whole trace (and re-simulates it when its hashes are of another
            // definition, each update's new hash going to the scratch file) one chunk at a time; the
            // second converts it, also one chunk at a time, reading the new hashes back in update order.
            try (TraceStream trace = TraceReader.stream(in, limits)) {
                version = TraceReader.version(trace.runMetadata());
                if (trace.hashDefinition() == StateHash.DEFINITION) {
                    trace.finish();
                } else {
                    String recorded = trace.hashDefinition() == 0 ? "hashes of an unnamed state-hash definition"
                            : "hashes of state-hash definition " + trace.hashDefinition();
                    spill = new SpilledHashes(out.scratch("hashes"));
                    ReplayResult replay = Replayer.walkingWithHashes(trace, spill).replay();
                    if (replay.matches()) {
                        hashes = spill;
                        note = recorded + " recomputed with definition " + StateHash.DEFINITION
                                + " (re-simulated: every state matches by its bits)";
                    } else {
                        note = recorded + " kept, hash_version unchanged: they cannot be recomputed, the re-simulation"
                                + " differs (" + replay.divergence().describe() + ")";
                    }
                }
            } catch (TraceStream.ReadFailure e) {
                e.rethrowCause();
                throw e;
            } catch (UncheckedIOException e) {
                throw e.getCause();
            }
            long messages;
            if (version == TraceFormat.VERSION_1) {
                messages = convert(in, limits, out, hashes);
            } else {
                try (OutputStream stream = out.open()) {
                    messages = ProtobufRehash.copy(in, limits, stream, hashes);
                }
            }
            out.commit();
            return new Result(messages, out.target(), note, version);
        } finally {
            if (spill != null) {
                spill.close();
            }
        }
    }

    /** The format-1 trace {@code in} written in format 2; returns the number of messages. */
    private static long convert(Path in, ReadOptions limits, OutputFile out, SpilledHashes hashes) throws IOException {
        try (McapIndexedReader reader = McapIndexedReader.open(in, limits); OutputStream stream = out.open();
                McapWriter writer = new McapWriter(stream, McapWriterOptions.builder()
                        .chunkSize(RecordingOptions.DEFAULT_CHUNK_BYTES).build())) {
            Map<String, String> run = metadata(reader, TraceFormat.RUN_METADATA);
            run.put("format_version", Integer.toString(TraceFormat.VERSION));
            if (hashes != null) {
                run.put(TraceFormat.HASH_VERSION, Integer.toString(StateHash.DEFINITION));
            }
            writer.writeHeader(reader.header());
            writer.writeMetadata(new Metadata(TraceFormat.RUN_METADATA, run));
            writer.writeMetadata(new Metadata(TraceFormat.ENVIRONMENT_METADATA,
                    metadata(reader, TraceFormat.ENVIRONMENT_METADATA)));
            for (TraceChannel channel : TraceChannel.values()) {
                if (!channel.isFoxglove() && !channel.isContacts()) {
                    writer.writeSchema(new Schema(channel.id, channel.schemaName, "protobuf",
                            TraceDescriptors.schemaData(channel)));
                    writer.writeChannel(new Channel(channel.id, channel.id, channel.topic, "protobuf", Map.of()));
                }
            }
            long messages = copyMessages(reader, writer, hashes);
            writer.finish();
            return messages;
        }
    }

    /** Copies every message converted; with {@code hashes}, the state hashes replaced by the re-simulated ones. */
    private static long copyMessages(McapIndexedReader reader, McapWriter writer, SpilledHashes hashes) throws IOException {
        long count = 0;
        MessageCursor cursor = reader.messages(new MessageQuery(TOPICS, 0, MessageQuery.NO_END));
        for (MessageView view = cursor.next(); view != null; view = cursor.next()) {
            String topic = view.channel().topic();
            Message m = view.message();
            String where = "/" + topic.substring(1) + " message " + m.sequence();
            JsonNode node = TraceJson.parse(m.data(), where);
            if (topic.equals(TraceFormat.SCENE)) {
                writer.writeAttachment(new Attachment(0, 0, TraceJson.text(node, "sourceFile", where),
                        ProtobufTraceWriter.SOURCE_MEDIA_TYPE,
                        TraceJson.text(node, "source", where).getBytes(StandardCharsets.UTF_8)));
            }
            if (hashes != null) {
                rehash(topic, node, hashes, where);
            }
            byte[] data = JsonToProtobuf.convert(topic, node, where);
            TraceChannel channel = TraceChannel.ofTopic(topic);
            writer.writeMessage(new Message(channel.id, m.sequence(), m.logTime(), m.publishTime(), data));
            count++;
        }
        return count;
    }

    /** A format-1 {@code /state} or {@code /keyframes} message's hashes (16 hex digits) set to the re-simulated ones. */
    private static void rehash(String topic, JsonNode node, SpilledHashes hashes, String where) throws IOException {
        if (!topic.equals(TraceFormat.STATE) && !topic.equals(TraceFormat.KEYFRAMES)) {
            return;
        }
        long update = TraceJson.child(node, "update", where).asLong();
        long hash = update < 1 ? 0 : hashes.get(update);
        if (hash == 0) {
            return;
        }
        String hex = DoubleBits.hex64(hash);
        ((ObjectNode) node).put("hash", hex);
        if (topic.equals(TraceFormat.KEYFRAMES) && node.get("world") instanceof ObjectNode world) {
            world.put("stateHash", hex);
        }
    }

    private static Map<String, String> metadata(McapIndexedReader reader, String name) throws IOException {
        for (MetadataIndex index : reader.summary().metadataIndexes()) {
            if (index.name().equals(name)) {
                return new TreeMap<>(reader.readMetadata(index).metadata());
            }
        }
        return new TreeMap<>();
    }
}
