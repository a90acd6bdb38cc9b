package spacetow.trace;

import com.fasterxml.jackson.databind.node.ObjectNode;
import com.google.protobuf.CodedInputStream;
import com.google.protobuf.WireFormat;
import crappy.world.StateHash;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.TreeMap;
import spacetow.mcap.Attachment;
import spacetow.mcap.Channel;
import spacetow.mcap.Header;
import spacetow.mcap.McapRecord;
import spacetow.mcap.McapStreamReader;
import spacetow.mcap.McapWriter;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.Message;
import spacetow.mcap.Metadata;
import spacetow.mcap.ReadOptions;
import spacetow.mcap.Schema;
import spacetow.trace.proto.Keyframe;
import spacetow.trace.proto.State;

/**
 * {@code trace upgrade} of a format-2 trace: every record copied in file order (header, metadata,
 * schemas, channels, messages with their sequence and log times, attachments), and, when the
 * re-simulation gave new hashes, the state hashes replaced in place. The hash is a {@code fixed64}
 * field (the {@code /state} message's {@code hash}, the keyframe's {@code hash} and its world's
 * {@code state_hash}), so its eight bytes are overwritten where they are: every other byte of the
 * message stays as it was written. Summary and index records are not copied; the writer makes its own.
 */
final class ProtobufRehash {
    /** Field numbers in spacetow/state.proto and spacetow/keyframe.proto. */
    private static final int STATE_HASH = 3;
    private static final int KEYFRAME_HASH = 2;
    private static final int KEYFRAME_WORLD = 5;
    private static final int WORLD_STATE_HASH = 5;

    private ProtobufRehash() {
    }

    /**
     * Copies {@code in} to {@code out}; with {@code hashes} (by update, 0 where the replay made
     * none) the state and keyframe hashes are replaced by them and the run metadata's
     * {@code hash_version} set to this engine's. Returns the number of messages copied.
     */
    static long copy(Path in, ReadOptions limits, OutputStream out, SpilledHashes hashes) throws IOException {
        Map<Integer, String> topics = new TreeMap<>();
        long messages = 0;
        try (InputStream input = Files.newInputStream(in);
                McapWriter writer = new McapWriter(out, McapWriterOptions.builder()
                        .chunkSize(RecordingOptions.DEFAULT_CHUNK_BYTES).build())) {
            McapStreamReader reader = new McapStreamReader(input, new ReadOptions(true, true, limits.maxChunkBytes()));
            for (McapRecord r = reader.next(); r != null; r = reader.next()) {
                if (r instanceof Header h) {
                    writer.writeHeader(h);
                } else if (r instanceof Metadata m) {
                    writer.writeMetadata(hashes == null ? m : withHashVersion(m));
                } else if (r instanceof Schema s) {
                    writer.writeSchema(s);
                } else if (r instanceof Channel c) {
                    topics.put(c.id(), c.topic());
                    writer.writeChannel(c);
                } else if (r instanceof Message m) {
                    writer.writeMessage(hashes == null ? m : rehashed(m, topics.get(m.channelId()), hashes));
                    messages++;
                } else if (r instanceof Attachment a) {
                    writer.writeAttachment(new Attachment(a.logTime(), a.createTime(), a.name(), a.mediaType(), a.data()));
                }
            }
            writer.finish();
        }
        return messages;
    }

    private static Metadata withHashVersion(Metadata m) {
        if (!m.name().equals(TraceFormat.RUN_METADATA)) {
            return m;
        }
        Map<String, String> values = new TreeMap<>(m.metadata());
        values.put(TraceFormat.HASH_VERSION, Integer.toString(StateHash.DEFINITION));
        return new Metadata(m.name(), values);
    }

    /** A {@code /state} or {@code /keyframes} message with its hashes replaced; any other message as it is. */
    private static Message rehashed(Message m, String topic, SpilledHashes hashes) throws IOException {
        boolean state = TraceFormat.STATE.equals(topic);
        if (!state && !TraceFormat.KEYFRAMES.equals(topic)) {
            return m;
        }
        long update = update(m.data());
        long hash = update < 1 ? 0 : hashes.get(update);
        if (hash == 0) {
            return m;
        }
        byte[] data = m.data().clone();
        boolean replaced;
        if (state) {
            replaced = overwrite(data, fixed64(data, 0, data.length, STATE_HASH), hash);
        } else {
            int[] world = nested(data, KEYFRAME_WORLD);
            replaced = overwrite(data, fixed64(data, 0, data.length, KEYFRAME_HASH), hash)
                    && world != null && overwrite(data, fixed64(data, world[0], world[1], WORLD_STATE_HASH), hash);
        }
        if (!replaced) {
            data = rebuilt(state, m.data(), hash);
        }
        return new Message(m.channelId(), m.sequence(), m.logTime(), m.publishTime(), data);
    }

    /**
     * The message decoded and encoded again with the new hash, for the cases where there are no
     * eight bytes to overwrite: a recorded hash of 0 (proto3 leaves the field out) or a keyframe
     * of the older kind whose world is JSON text.
     */
    private static byte[] rebuilt(boolean state, byte[] data, long hash) throws IOException {
        if (state) {
            return State.parseFrom(data).toBuilder().setHash(hash).build().toByteArray();
        }
        Keyframe.Builder keyframe = Keyframe.parseFrom(data).toBuilder()
                .setHash(hash);
        if (keyframe.hasWorld()) {
            keyframe.getWorldBuilder().setStateHash(hash);
        } else if (!keyframe.getWorldJson().isEmpty()) {
            ObjectNode world = (ObjectNode) TraceJson.parse(keyframe.getWorldJson().getBytes(StandardCharsets.UTF_8),
                    "keyframe world_json");
            world.put("stateHash", DoubleBits.hex64(hash));
            keyframe.setWorldJson(world.toString());
        }
        return keyframe.build().toByteArray();
    }

    /** The message's field 1, its update (0 when absent). */
    private static long update(byte[] data) throws IOException {
        CodedInputStream in = CodedInputStream.newInstance(data);
        while (!in.isAtEnd()) {
            int tag = in.readTag();
            if (tag == tag(1, WireFormat.WIRETYPE_VARINT)) {
                return in.readUInt64();
            }
            in.skipField(tag);
        }
        return 0;
    }

    /** Offset of the value of the first fixed64 field {@code field} in {@code data[from, to)}, or -1. */
    private static int fixed64(byte[] data, int from, int to, int field) throws IOException {
        CodedInputStream in = CodedInputStream.newInstance(data, from, to - from);
        while (!in.isAtEnd()) {
            int tag = in.readTag();
            if (tag == tag(field, WireFormat.WIRETYPE_FIXED64)) {
                return from + in.getTotalBytesRead();
            }
            in.skipField(tag);
        }
        return -1;
    }

    /** Start and end of the payload of the top-level length-delimited field {@code field}, or null. */
    private static int[] nested(byte[] data, int field) throws IOException {
        CodedInputStream in = CodedInputStream.newInstance(data);
        while (!in.isAtEnd()) {
            int tag = in.readTag();
            if (tag == tag(field, WireFormat.WIRETYPE_LENGTH_DELIMITED)) {
                int length = in.readRawVarint32();
                int start = in.getTotalBytesRead();
                return new int[] {start, start + length};
            }
            in.skipField(tag);
        }
        return null;
    }

    /** A field's tag: its number and wire type (WireFormat.makeTag is not public). */
    private static int tag(int field, int wireType) {
        return field << 3 | wireType;
    }

    /** Writes {@code value} little-endian (as fixed64 is encoded) at {@code offset}; false when there is no field (-1). */
    private static boolean overwrite(byte[] data, int offset, long value) {
        if (offset < 0) {
            return false;
        }
        for (int i = 0; i < 8; i++) {
            data[offset + i] = (byte) (value >>> (8 * i));
        }
        return true;
    }
}
