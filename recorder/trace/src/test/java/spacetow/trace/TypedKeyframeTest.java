package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.protobuf.InvalidProtocolBufferException;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.InputScript;
import spacetow.mcap.McapRecord;
import spacetow.mcap.Message;
import spacetow.mcap.ReadOptions;
import spacetow.trace.proto.Keyframe;

/**
 * Format-2 keyframes are typed messages (world, session), not JSON text; a format-2 trace written
 * before the typed fields, whose keyframes carry world_json and session_json, reads as the same
 * keyframes and still resumes a replay.
 */
class TypedKeyframeTest {
    @TempDir
    Path dir;

    @Test
    void keyframesAreTypedAndTheJsonTextOfOlderTracesReadsTheSame() throws IOException {
        Path scriptFile = TraceFiles.script(1, "lose");
        InputScript script = TraceFiles.script(scriptFile);
        Path typed = dir.resolve("typed.mcap");
        Recorder.record(Runs.level(1, scriptFile.getFileName().toString(), TraceFiles.read(scriptFile), Map.of(), 1),
                script.frames(), script.size(), RecordingOptions.defaults().withKeyframeEvery(100), typed);

        List<Keyframe> keyframes = new ArrayList<>();
        Path legacy = dir.resolve("legacy.mcap");
        McapRecordCopy.copy(typed, legacy, r -> asJsonText(r, keyframes));
        assertTrue(keyframes.size() >= 10, "keyframes: " + keyframes.size());
        for (Keyframe k : keyframes) {
            assertTrue(k.hasWorld() && k.hasSession(), "keyframe " + k.getUpdate() + " is typed");
            assertTrue(k.getWorldJson().isEmpty() && k.getSessionJson().isEmpty());
            assertEquals(k.getHash(), k.getWorld().getStateHash());
            assertFalse(k.getWorld().getBodiesList().isEmpty());
        }

        Trace fromTyped = TraceReader.read(typed);
        Trace fromText = TraceReader.read(legacy);
        assertEquals(fromTyped.keyframes(), fromText.keyframes());
        long from = keyframes.get(keyframes.size() / 2).getUpdate() + 7;
        Replayer resumed = new Replayer(TraceReader.readFrom(legacy, ReadOptions.defaults(), from));
        assertTrue(resumed.canResume(from));
        assertEquals(null, resumed.replay(from).divergence());
    }

    /** A typed keyframe message (collected into {@code seen}) rewritten as older traces hold it: JSON text. */
    private static McapRecord asJsonText(McapRecord r, List<Keyframe> seen) {
        if (!(r instanceof Message m) || m.channelId() != TraceChannel.KEYFRAMES.id) {
            return r;
        }
        try {
            Keyframe k = Keyframe.parseFrom(m.data());
            seen.add(k);
            TraceJson.Buffer json = new TraceJson.Buffer();
            String world = new String(json.write(g -> KeyframeWorldProto.writeJson(g, k.getWorld(), "world")),
                    StandardCharsets.UTF_8);
            String session = new String(json.write(g -> KeyframeSessionProto.writeJson(g, k.getSession())),
                    StandardCharsets.UTF_8);
            byte[] data = Keyframe.newBuilder().setUpdate(k.getUpdate()).setHash(k.getHash()).setWorldJson(world)
                    .setSessionJson(session).build().toByteArray();
            return new Message(m.channelId(), m.sequence(), m.logTime(), m.publishTime(), data);
        } catch (InvalidProtocolBufferException e) {
            throw new UncheckedIOException(e);
        }
    }
}
