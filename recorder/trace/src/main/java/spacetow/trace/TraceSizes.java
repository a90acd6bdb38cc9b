package spacetow.trace;

import com.github.luben.zstd.Zstd;
import com.google.protobuf.Descriptors.FieldDescriptor;
import com.google.protobuf.InvalidProtocolBufferException;
import java.io.IOException;
import java.io.InputStream;
import java.io.PrintWriter;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.function.UnaryOperator;
import spacetow.mcap.Channel;
import spacetow.mcap.McapRecord;
import spacetow.mcap.McapStreamReader;
import spacetow.mcap.Message;
import spacetow.mcap.ReadOptions;
import spacetow.trace.proto.Body;
import spacetow.trace.proto.State;

/**
 * Where the bytes of a format-2 trace go ({@code spacetow bench record --sizes}): the file's
 * records by type as they are on disk (chunks compressed, indexes and summary not), then per
 * channel its messages' record bytes and what they cost compressed alone at the given zstd level,
 * then per field of {@code /state} what leaving that field out of every message would save once
 * compressed (its marginal cost: the channel compressed with it minus without it). A channel's or
 * a field's compressed cost is measured apart from the rest, so the parts do not add up exactly to
 * the chunks; they say where the bytes are, which is what a change to the encoding needs to know.
 */
public final class TraceSizes {
    /** Bytes of a Message record besides its data: opcode, length, channel, sequence, two times. */
    private static final int MESSAGE_OVERHEAD = 1 + 8 + 2 + 4 + 8 + 8;

    private TraceSizes() {
    }

    public static void report(PrintWriter out, Path file, int level) throws IOException {
        out.printf(Locale.ROOT, "%s: %d bytes%n", file, Files.size(file));
        out.println("records as stored:");
        recordsAsStored(file).forEach((type, bytes) -> out.printf(Locale.ROOT, "  %-16s %9d%n", type, bytes));
        Map<String, List<byte[]>> channels = messagesByTopic(file);
        out.printf(Locale.ROOT, "channels (records uncompressed; zstd %d of the channel alone):%n", level);
        out.printf(Locale.ROOT, "  %-22s %8s %10s %10s %9s%n", "topic", "messages", "records B", "zstd B", "B/message");
        for (Map.Entry<String, List<byte[]>> e : channels.entrySet()) {
            List<byte[]> messages = e.getValue();
            long compressed = compressed(messages, level);
            out.printf(Locale.ROOT, "  %-22s %8d %10d %10d %9.2f%n", e.getKey(), messages.size(), records(messages),
                    compressed, (double) compressed / messages.size());
        }
        List<byte[]> states = channels.getOrDefault(TraceFormat.STATE, List.of());
        if (!states.isEmpty()) {
            stateFields(out, states, level);
        }
        out.flush();
    }

    /** Bytes per record type at the top level of the file (a chunk as stored, compressed), magic included. */
    private static Map<String, Long> recordsAsStored(Path file) throws IOException {
        Map<String, Long> sizes = new TreeMap<>();
        try (InputStream in = Files.newInputStream(file);
             McapStreamReader reader = new McapStreamReader(in, new ReadOptions(true, false))) {
            long before = 0;
            for (McapRecord record = reader.next(); record != null; record = reader.next()) {
                sizes.merge(record.getClass().getSimpleName(), reader.position() - before, Long::sum);
                before = reader.position();
            }
        }
        return sizes;
    }

    /** Every message's payload, by topic in name order. */
    static Map<String, List<byte[]>> messagesByTopic(Path file) throws IOException {
        Map<Integer, String> topics = new TreeMap<>();
        Map<String, List<byte[]>> messages = new TreeMap<>();
        try (InputStream in = Files.newInputStream(file); McapStreamReader reader = new McapStreamReader(in)) {
            for (McapRecord record = reader.next(); record != null; record = reader.next()) {
                if (record instanceof Channel channel) {
                    topics.put(channel.id(), channel.topic());
                } else if (record instanceof Message message) {
                    messages.computeIfAbsent(topics.get(message.channelId()), t -> new ArrayList<>()).add(message.data());
                }
            }
        }
        return messages;
    }

    /**
     * Each field of {@code /state} and of its bodies: its bytes on the wire, and what the channel
     * compressed would lose without it.
     */
    private static void stateFields(PrintWriter out, List<byte[]> states, int level) throws IOException {
        List<State> parsed = new ArrayList<>(states.size());
        for (byte[] data : states) {
            try {
                parsed.add(State.parseFrom(data));
            } catch (InvalidProtocolBufferException e) {
                throw new IOException("a /state message does not decode as spacetow.State: " + e.getMessage(), e);
            }
        }
        long whole = compressed(states, level);
        out.printf(Locale.ROOT, "/state fields (saved without the field: in the records, and zstd %d):%n", level);
        out.printf(Locale.ROOT, "  %-26s %10s %10s%n", "field", "records B", "zstd B");
        for (FieldDescriptor field : State.getDescriptor().getFields()) {
            if (field.getNumber() != State.BODIES_FIELD_NUMBER) {
                fieldRow(out, "State." + field.getName(), parsed, s -> s.toBuilder().clearField(field).build(), whole, level);
            }
        }
        for (FieldDescriptor field : Body.getDescriptor().getFields()) {
            fieldRow(out, "Body." + field.getName(), parsed, s -> withoutBodyField(s, field), whole, level);
        }
    }

    private static void fieldRow(PrintWriter out, String name, List<State> states, UnaryOperator<State> without,
            long whole, int level) {
        List<byte[]> reduced = new ArrayList<>(states.size());
        long wire = 0;
        for (State s : states) {
            byte[] data = without.apply(s).toByteArray();
            wire += s.getSerializedSize() - data.length;
            reduced.add(data);
        }
        out.printf(Locale.ROOT, "  %-26s %10d %10d%n", name, wire, whole - compressed(reduced, level));
    }

    private static State withoutBodyField(State state, FieldDescriptor field) {
        State.Builder b = state.toBuilder();
        for (int i = 0; i < b.getBodiesCount(); i++) {
            b.setBodies(i, b.getBodies(i).toBuilder().clearField(field));
        }
        return b.build();
    }

    /** The messages' record bytes: data plus the Message record's fixed fields. */
    private static long records(List<byte[]> messages) {
        long n = 0;
        for (byte[] m : messages) {
            n += MESSAGE_OVERHEAD + m.length;
        }
        return n;
    }

    /**
     * The messages compressed in one piece as Message records, the way a chunk holds them: each
     * behind its opcode, length, channel, sequence and times (an update's log time every 20 ms).
     */
    private static long compressed(List<byte[]> messages, int level) {
        ByteBuffer all = ByteBuffer.allocate((int) records(messages)).order(ByteOrder.LITTLE_ENDIAN);
        int sequence = 0;
        for (byte[] m : messages) {
            sequence++;
            long time = sequence * 20_000_000L;
            all.put((byte) 0x05).putLong(MESSAGE_OVERHEAD - 9 + m.length).putShort((short) 0).putInt(sequence)
                    .putLong(time).putLong(time).put(m);
        }
        return Zstd.compress(all.array(), level).length;
    }
}
