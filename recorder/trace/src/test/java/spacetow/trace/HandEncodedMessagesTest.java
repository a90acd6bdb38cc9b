package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.protobuf.InvalidProtocolBufferException;
import foxglove.FrameTransformsOuterClass.FrameTransforms;
import foxglove.LogOuterClass.Log;
import foxglove.SceneUpdateOuterClass.SceneUpdate;
import java.io.IOException;
import java.nio.file.Path;
import java.util.EnumMap;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import spacetow.mcap.Message;
import spacetow.trace.proto.Contacts;
import spacetow.trace.proto.Event;
import spacetow.trace.proto.Input;
import spacetow.trace.proto.Keyframe;
import spacetow.trace.proto.Scene;
import spacetow.trace.proto.State;

/**
 * The messages the recorder encodes by hand ({@code /input}, {@code /state}, {@code /events},
 * {@code /contacts}) are byte for byte what the generated Protobuf code writes: every message of
 * every channel, parsed against its descriptor and serialised again, gives back its own bytes
 * (Protobuf serialises a parsed message in field-number order with proto3's presence rules, as
 * the builders did before). Level 1 with Foxglove and contacts, and the joints scene.
 */
class HandEncodedMessagesTest {
    @TempDir
    Path dir;

    static Stream<Arguments> runs() {
        Path level1 = TraceFiles.script(1, "complete");
        return Stream.of(
                Arguments.of("level 1", Runs.level(1, level1.getFileName().toString(), TraceFiles.read(level1),
                        Map.of(), Runs.DEFAULT_SEED), TraceFiles.script(level1).frames().size()),
                Arguments.of("joints scene", TraceFiles.scene("joints.json"), 400));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("runs")
    void everyMessageIsWhatTheGeneratedCodeWrites(String name, RunInfo run, int updates)
            throws IOException {
        Path file = dir.resolve("trace.mcap");
        Path script = TraceFiles.script(1, "complete");
        Recorder.record(run, TraceFiles.script(script).frames(), updates,
                RecordingOptions.defaults().withFoxglove(true).withContacts(true), file);
        Map<TraceChannel, Integer> seen = new EnumMap<>(TraceChannel.class);
        for (Message m : TraceFiles.messages(file)) {
            TraceChannel channel = channel(m.channelId());
            assertArrayEquals(m.data(), reserialised(channel, m.data()),
                    name + ": " + channel.topic + " message " + m.sequence() + " differs from the generated code's bytes");
            seen.merge(channel, 1, Integer::sum);
        }
        for (TraceChannel handEncoded : new TraceChannel[] {TraceChannel.STATE, TraceChannel.CONTACTS}) {
            assertTrue(seen.containsKey(handEncoded), name + ": no " + handEncoded.topic + " message");
        }
        if (run.kind().equals("game")) {
            assertTrue(seen.containsKey(TraceChannel.EVENTS) && seen.containsKey(TraceChannel.INPUT),
                    name + ": events and input recorded");
        }
    }

    /** Through the generated class, which (unlike a dynamic message) drops a zero that proto3 leaves out. */
    private static byte[] reserialised(TraceChannel channel, byte[] data) throws InvalidProtocolBufferException {
        return switch (channel) {
            case INPUT -> Input.parseFrom(data).toByteArray();
            case STATE -> State.parseFrom(data).toByteArray();
            case EVENTS -> Event.parseFrom(data).toByteArray();
            case SCENE -> Scene.parseFrom(data).toByteArray();
            case KEYFRAMES -> Keyframe.parseFrom(data).toByteArray();
            case CONTACTS -> Contacts.parseFrom(data).toByteArray();
            case FOXGLOVE_SCENE, FOXGLOVE_LEVEL, FOXGLOVE_CONTACTS -> SceneUpdate.parseFrom(data).toByteArray();
            case FOXGLOVE_LOG -> Log.parseFrom(data).toByteArray();
            case FOXGLOVE_TRANSFORMS -> FrameTransforms.parseFrom(data).toByteArray();
        };
    }

    private static TraceChannel channel(int id) {
        for (TraceChannel c : TraceChannel.values()) {
            if (c.id == id) {
                return c;
            }
        }
        throw new IllegalStateException("no channel " + id);
    }
}
