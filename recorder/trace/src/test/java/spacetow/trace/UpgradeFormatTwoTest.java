package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.protobuf.InvalidProtocolBufferException;
import crappy.world.StateHash;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.InputScript;
import spacetow.mcap.Message;
import spacetow.trace.proto.Body;
import spacetow.trace.proto.Keyframe;
import spacetow.trace.proto.State;

/**
 * {@code trace upgrade} of a format-2 trace whose hashes are of an older state-hash definition (no
 * {@code hash_version}, every hash changed): when the re-simulation matches every state by its
 * bits, the result's messages are byte for byte those of a fresh recording of the same run; when it
 * does not, the hashes stay as they were and the reason is given.
 */
class UpgradeFormatTwoTest {
    @TempDir
    Path dir;

    private Path fresh;

    @BeforeEach
    void record() throws IOException {
        Path scriptFile = TraceFiles.script(1, "crash");
        InputScript script = TraceFiles.script(scriptFile);
        RunInfo run = Runs.level(1, scriptFile.getFileName().toString(), TraceFiles.read(scriptFile), Map.of(), 1);
        fresh = dir.resolve("fresh.mcap");
        Recorder.record(run, script.frames(), 300, RecordingOptions.defaults().withKeyframeEvery(100).withFoxglove(true),
                fresh);
    }

    @Test
    void olderHashesAreRewrittenToThoseOfAFreshRecording() throws IOException {
        Path old = oldHashes(0);
        TraceUpgrade.Result result = TraceUpgrade.upgrade(old, dir.resolve("upgraded.mcap"));
        assertEquals("hashes of an unnamed state-hash definition recomputed with definition " + StateHash.DEFINITION
                + " (re-simulated: every state matches by its bits)", result.hashes());
        assertEquals(TraceFormat.VERSION, result.fromVersion());
        assertNotEquals(describe(fresh), describe(old), "the fixture's hashes differ from a fresh recording's");
        assertEquals(describe(fresh), describe(result.file()));
        Trace upgraded = TraceReader.read(result.file());
        assertEquals(TraceReader.read(fresh).runMetadata(), upgraded.runMetadata());
        assertTrue(new Replayer(upgraded).replay().matches());
    }

    @Test
    void hashesAreKeptAndTheReasonGivenWhenTheReSimulationDiffers() throws IOException {
        Path old = oldHashes(150);
        TraceUpgrade.Result result = TraceUpgrade.upgrade(old, dir.resolve("upgraded.mcap"));
        assertTrue(result.hashes().startsWith("hashes of an unnamed state-hash definition kept, hash_version unchanged:"
                + " they cannot be recomputed, the re-simulation differs (first divergence at update 150"), result.hashes());
        assertEquals(describe(old), describe(result.file()));
        assertEquals(0, TraceReader.read(result.file()).hashDefinition());
    }

    @Test
    void aTraceOfThisDefinitionIsCopiedUnchanged() throws IOException {
        TraceUpgrade.Result result = TraceUpgrade.upgrade(fresh, dir.resolve("copy.mcap"));
        assertEquals("hashes of state-hash definition " + StateHash.DEFINITION + ", as recorded", result.hashes());
        assertEquals(describe(fresh), describe(result.file()));
    }

    /** Every message as one line: channel, sequence, times and the data in hex. */
    private static List<String> describe(Path file) {
        List<String> lines = new ArrayList<>();
        for (Message m : TraceFiles.messages(file)) {
            lines.add(m.channelId() + " " + m.sequence() + " " + m.logTime() + " " + m.publishTime() + " "
                    + HexFormat.of().formatHex(m.data()));
        }
        return lines;
    }

    /**
     * The fresh trace without {@code hash_version}, every state and keyframe hash inverted (as if
     * made by another definition) and, when {@code changed} is not 0, the first body's x of that
     * update's state one ulp off.
     */
    private Path oldHashes(long changed) throws IOException {
        return OlderHashes.copy(fresh, dir.resolve("old-" + changed + ".mcap"),
                (topic, data) -> topic.equals(TraceFormat.STATE) ? state(data, changed) : keyframe(data));
    }

    private static byte[] state(byte[] data, long changed) {
        try {
            State.Builder state = State.parseFrom(data).toBuilder();
            state.setHash(~state.getHash());
            if (state.getUpdate() == changed) {
                Body.Builder body = state.getBodiesBuilder(0);
                body.setX(Math.nextUp(body.getX()));
            }
            return state.build().toByteArray();
        } catch (InvalidProtocolBufferException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static byte[] keyframe(byte[] data) {
        try {
            Keyframe.Builder keyframe = Keyframe.parseFrom(data).toBuilder();
            keyframe.setHash(~keyframe.getHash());
            keyframe.getWorldBuilder().setStateHash(keyframe.getHash());
            return keyframe.build().toByteArray();
        } catch (InvalidProtocolBufferException e) {
            throw new UncheckedIOException(e);
        }
    }
}
