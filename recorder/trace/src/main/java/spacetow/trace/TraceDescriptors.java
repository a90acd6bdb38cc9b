package spacetow.trace;

import com.google.protobuf.DescriptorProtos.FileDescriptorSet;
import com.google.protobuf.Descriptors.Descriptor;
import com.google.protobuf.Descriptors.FileDescriptor;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import spacetow.trace.proto.Contacts;
import spacetow.trace.proto.Event;
import spacetow.trace.proto.Input;
import spacetow.trace.proto.Keyframe;
import spacetow.trace.proto.Scene;
import spacetow.trace.proto.State;

/**
 * The Protobuf schemas of a version-2 trace: per channel, the message descriptor compiled from
 * {@code src/main/proto} and the {@code FileDescriptorSet} embedded as its MCAP schema (the
 * message's file and every file it imports, imports first, as MCAP's protobuf profile asks).
 */
final class TraceDescriptors {

    static Descriptor descriptor(TraceChannel channel) {
        return switch (channel) {
            case INPUT -> Input.getDescriptor();
            case STATE -> State.getDescriptor();
            case EVENTS -> Event.getDescriptor();
            case SCENE -> Scene.getDescriptor();
            case KEYFRAMES -> Keyframe.getDescriptor();
            case CONTACTS -> Contacts.getDescriptor();
            case FOXGLOVE_SCENE, FOXGLOVE_LEVEL, FOXGLOVE_CONTACTS -> foxglove.SceneUpdateOuterClass.SceneUpdate.getDescriptor();
            case FOXGLOVE_LOG -> foxglove.LogOuterClass.Log.getDescriptor();
            case FOXGLOVE_TRANSFORMS -> foxglove.FrameTransformsOuterClass.FrameTransforms.getDescriptor();
        };
    }

    /** Each channel's schema data by ordinal, serialised once: every recording writes them. */
    private static final byte[][] SCHEMA_DATA = allSchemaData();

    private TraceDescriptors() {
    }

    /** The schema record's data: a serialized FileDescriptorSet (a copy, the caller's to keep). */
    static byte[] schemaData(TraceChannel channel) {
        return SCHEMA_DATA[channel.ordinal()].clone();
    }

    private static byte[][] allSchemaData() {
        TraceChannel[] channels = TraceChannel.values();
        byte[][] data = new byte[channels.length][];
        for (TraceChannel channel : channels) {
            data[channel.ordinal()] = serialize(channel);
        }
        return data;
    }

    private static byte[] serialize(TraceChannel channel) {
        Set<FileDescriptor> files = new LinkedHashSet<>();
        addWithImports(descriptor(channel).getFile(), files);
        FileDescriptorSet.Builder set = FileDescriptorSet.newBuilder();
        for (FileDescriptor file : files) {
            set.addFile(file.toProto());
        }
        return set.build().toByteArray();
    }

    /** Depth first, imports before the file, each once; the order of imports as declared, so the bytes are stable. */
    private static void addWithImports(FileDescriptor file, Set<FileDescriptor> files) {
        if (files.contains(file)) {
            return;
        }
        List<FileDescriptor> imports = new ArrayList<>(file.getDependencies());
        for (FileDescriptor dependency : imports) {
            addWithImports(dependency, files);
        }
        files.add(file);
    }
}
