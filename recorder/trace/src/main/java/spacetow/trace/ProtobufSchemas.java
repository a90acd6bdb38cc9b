package spacetow.trace;

import com.google.protobuf.DescriptorProtos.FileDescriptorProto;
import com.google.protobuf.DescriptorProtos.FileDescriptorSet;
import com.google.protobuf.Descriptors.DescriptorValidationException;
import com.google.protobuf.Descriptors.FileDescriptor;
import com.google.protobuf.InvalidProtocolBufferException;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import spacetow.mcap.Channel;
import spacetow.mcap.Schema;
import spacetow.mcap.Summary;

/**
 * Checks the channels and schemas of a format-2 trace before its messages are read: each of our
 * channels is Protobuf-encoded, its schema is the message type this format names, and its
 * {@code FileDescriptorSet} parses and defines that type; {@code /scene} and {@code /state} are
 * present. Each failure is one {@link TraceFormatException} naming the channel and what was expected.
 */
final class ProtobufSchemas {
    private static final Set<TraceChannel> REQUIRED = Set.of(TraceChannel.SCENE, TraceChannel.STATE);
    private static final List<TraceChannel> OURS = List.of(TraceChannel.INPUT, TraceChannel.STATE,
            TraceChannel.EVENTS, TraceChannel.SCENE, TraceChannel.KEYFRAMES, TraceChannel.CONTACTS);

    private ProtobufSchemas() {
    }

    static void check(Summary summary) {
        for (TraceChannel expected : OURS) {
            Channel channel = find(summary, expected.topic);
            if (channel == null) {
                if (REQUIRED.contains(expected)) {
                    throw new TraceFormatException("channel " + expected.topic + " is missing, expected a "
                            + expected.schemaName + " channel (protobuf)");
                }
                continue;
            }
            check(expected, channel, summary.schemas().get(channel.schemaId()));
        }
    }

    private static Channel find(Summary summary, String topic) {
        for (Channel channel : summary.channels().values()) {
            if (channel.topic().equals(topic)) {
                return channel;
            }
        }
        return null;
    }

    private static void check(TraceChannel expected, Channel channel, Schema schema) {
        String where = "channel " + expected.topic;
        if (!channel.messageEncoding().equals("protobuf")) {
            throw new TraceFormatException(where + " has message encoding '" + channel.messageEncoding()
                    + "', expected 'protobuf' in a format-2 trace");
        }
        if (schema == null || !schema.encoding().equals("protobuf") || !schema.name().equals(expected.schemaName)) {
            throw new TraceFormatException(where + " has schema " + (schema == null ? "none"
                    : "'" + schema.name() + "' (" + schema.encoding() + ")") + ", expected '" + expected.schemaName
                    + "' (protobuf)");
        }
        Map<String, FileDescriptor> files = build(schema.data(), where);
        String name = expected.schemaName;
        for (FileDescriptor file : files.values()) {
            if (file.findMessageTypeByName(name.substring(name.lastIndexOf('.') + 1)) != null
                    && file.getPackage().equals(name.substring(0, name.lastIndexOf('.')))) {
                return;
            }
        }
        throw new TraceFormatException(where + ": its schema's FileDescriptorSet does not define message " + name);
    }

    /** Every file of the set built against the others, by name; a set that does not parse or link is a format error. */
    static Map<String, FileDescriptor> build(byte[] data, String where) {
        FileDescriptorSet set;
        try {
            set = FileDescriptorSet.parseFrom(data);
        } catch (InvalidProtocolBufferException e) {
            throw new TraceFormatException(where + ": its schema does not parse as a FileDescriptorSet: " + e.getMessage(), e);
        }
        Map<String, FileDescriptorProto> protos = new HashMap<>();
        for (FileDescriptorProto file : set.getFileList()) {
            protos.put(file.getName(), file);
        }
        Map<String, FileDescriptor> built = new HashMap<>();
        for (FileDescriptorProto file : set.getFileList()) {
            build(file.getName(), protos, built, where, 0);
        }
        return built;
    }

    private static FileDescriptor build(String name, Map<String, FileDescriptorProto> protos,
            Map<String, FileDescriptor> built, String where, int depth) {
        FileDescriptor done = built.get(name);
        if (done != null) {
            return done;
        }
        FileDescriptorProto proto = protos.get(name);
        if (proto == null || depth > protos.size()) {
            throw new TraceFormatException(where + ": its schema's FileDescriptorSet "
                    + (proto == null ? "lacks " + name + ", which another file imports" : "has an import cycle at " + name));
        }
        FileDescriptor[] dependencies = new FileDescriptor[proto.getDependencyCount()];
        for (int i = 0; i < dependencies.length; i++) {
            dependencies[i] = build(proto.getDependency(i), protos, built, where, depth + 1);
        }
        try {
            FileDescriptor file = FileDescriptor.buildFrom(proto, dependencies);
            built.put(name, file);
            return file;
        } catch (DescriptorValidationException e) {
            throw new TraceFormatException(where + ": its schema's file " + name + " is not valid: " + e.getMessage(), e);
        }
    }
}
