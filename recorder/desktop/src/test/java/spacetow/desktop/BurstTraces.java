package spacetow.desktop;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import spacetow.input.InputScript;
import spacetow.mcap.AttachmentIndex;
import spacetow.mcap.Channel;
import spacetow.mcap.ChunkIndex;
import spacetow.mcap.Compression;
import spacetow.mcap.McapIndexedReader;
import spacetow.mcap.McapWriter;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.Message;
import spacetow.mcap.MessageCursor;
import spacetow.mcap.MessageQuery;
import spacetow.mcap.MessageView;
import spacetow.mcap.MetadataIndex;
import spacetow.mcap.Schema;
import spacetow.trace.Recorder;
import spacetow.trace.RecordingOptions;
import spacetow.trace.Runs;
import spacetow.trace.TraceFormat;
import spacetow.trace.proto.Event;
import spacetow.trace.proto.EventField;
import spacetow.trace.proto.State;

/**
 * A game trace whose bytes are concentrated in one stretch of updates: level 1 played idle for
 * {@value #UPDATES} updates (a keyframe every 500), each of updates {@value #BURST_FIRST} to
 * {@value #BURST_LAST} carrying one extra {@code /events} message of {@value #EVENT_BYTES} bytes
 * of text: 64 MiB there, about 1 KiB per update elsewhere, so the file's average bytes per update
 * says nothing of the stretch. The events change nothing the viewer shows (the states and
 * keyframes are the recorded ones). Written zstd-compressed, with or without indexes (then the
 * reader rebuilds the chunk indexes by scanning, and has no message indexes).
 */
public final class BurstTraces {
    public static final int UPDATES = 3000;
    public static final long BURST_FIRST = 1210;
    public static final long BURST_LAST = 1273;
    public static final int EVENT_BYTES = 1 << 20;

    private BurstTraces() {
    }

    /** Writes the trace into {@code dir} (named by {@code indexed}) and returns its path. */
    public static Path write(Path dir, boolean indexed) throws IOException {
        Path plain = dir.resolve("idle-" + indexed + ".plain.mcap");
        String script = UPDATES + " none\n";
        Recorder.record(Runs.level(1, "idle.txt", script, Map.of(), Runs.DEFAULT_SEED),
                InputScript.parse("idle.txt", script).frames(), UPDATES, RecordingOptions.defaults(), plain);
        Path out = dir.resolve("burst-" + (indexed ? "indexed" : "unindexed") + ".mcap");
        McapWriterOptions options = McapWriterOptions.builder().compression(Compression.ZSTD).indexes(indexed).build();
        try (McapIndexedReader in = McapIndexedReader.open(plain);
                OutputStream file = new BufferedOutputStream(Files.newOutputStream(out));
                McapWriter writer = new McapWriter(file, options)) {
            copyWithBurst(in, writer);
            writer.finish();
        }
        Files.delete(plain);
        return out;
    }

    /** Every record of {@code in}, and the burst's events after the states of its updates. */
    private static void copyWithBurst(McapIndexedReader in, McapWriter writer) throws IOException {
        writer.writeHeader(in.header());
        for (Schema schema : new TreeMap<>(in.summary().schemas()).values()) {
            writer.writeSchema(schema);
        }
        int events = 0;
        for (Channel channel : new TreeMap<>(in.summary().channels()).values()) {
            writer.writeChannel(channel);
            events = channel.topic().equals(TraceFormat.EVENTS) ? channel.id() : events;
        }
        for (AttachmentIndex index : in.summary().attachmentIndexes()) {
            writer.writeAttachment(in.readAttachment(index));
        }
        for (MetadataIndex index : in.summary().metadataIndexes()) {
            writer.writeMetadata(in.readMetadata(index));
        }
        Map<Integer, Long> sequences = new TreeMap<>();
        MessageCursor cursor = in.messages(new MessageQuery(Set.of(), 0, MessageQuery.NO_END));
        for (MessageView view = cursor.next(); view != null; view = cursor.next()) {
            Message message = view.message();
            write(writer, sequences, message.channelId(), message.logTime(), message.data());
            if (view.channel().topic().equals(TraceFormat.STATE)) {
                long update = State.parseFrom(message.data()).getUpdate();
                if (update >= BURST_FIRST && update <= BURST_LAST) {
                    write(writer, sequences, events, message.logTime(), event(update));
                }
            }
        }
    }

    private static void write(McapWriter writer, Map<Integer, Long> sequences, int channel, long logTime, byte[] data)
            throws IOException {
        long sequence = sequences.merge(channel, 1L, Long::sum);
        writer.writeMessage(new Message(channel, sequence, logTime, logTime, data));
    }

    private static byte[] event(long update) {
        return Event.newBuilder().setUpdate(update).setKind("burst").addFields(EventField.newBuilder()
                .setName("payload").setText("x".repeat(EVENT_BYTES))).build().toByteArray();
    }

    /** The bytes of a trace's records once decompressed, from its chunk indexes. */
    public static long decompressedBytes(Path trace) throws IOException {
        long bytes = 0;
        try (McapIndexedReader reader = McapIndexedReader.open(trace)) {
            for (ChunkIndex chunk : reader.summary().chunkIndexes()) {
                bytes += chunk.uncompressedSize();
            }
        }
        return bytes;
    }
}
