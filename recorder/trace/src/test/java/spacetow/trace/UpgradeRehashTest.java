package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import crappy.world.StateHash;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.InputScript;

/**
 * {@code trace upgrade} of a format-1 trace whose hashes are of another state-hash definition:
 * recomputed when the re-simulation matches every state by its bits, kept (and said why) when not.
 */
class UpgradeRehashTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    private Path recorded;

    @BeforeEach
    void record() throws IOException {
        Path scriptFile = TraceFiles.script(1, "crash");
        InputScript script = TraceFiles.script(scriptFile);
        RunInfo run = Runs.level(1, scriptFile.getFileName().toString(), TraceFiles.read(scriptFile), Map.of(), 1);
        recorded = dir.resolve("v1.mcap");
        Recorder.record(run, script.frames(), 300,
                RecordingOptions.defaults().withKeyframeEvery(100).withFormatVersion(TraceFormat.VERSION_1), recorded);
    }

    @Test
    void hashesOfAnUnnamedDefinitionAreRecomputedWhenEveryStateMatches() throws IOException {
        Path old = oldHashes(0);
        TraceUpgrade.Result result = TraceUpgrade.upgrade(old, dir.resolve("v2.mcap"));
        assertEquals("hashes of an unnamed state-hash definition recomputed with definition " + StateHash.DEFINITION
                + " (re-simulated: every state matches by its bits)", result.hashes());
        Trace upgraded = TraceReader.read(result.file());
        Trace original = TraceReader.read(recorded);
        assertEquals(StateHash.DEFINITION, upgraded.hashDefinition());
        for (StateRecord state : original.states().values()) {
            assertEquals(state.hash(), upgraded.states().get(state.update()).hash(), "hash of update " + state.update());
        }
        assertEquals(original.keyframes(), upgraded.keyframes());
        ReplayResult replay = new Replayer(upgraded).replay();
        assertTrue(replay.matches());
        assertNull(replay.hashNote(), "the upgraded trace compares by its hashes again");
    }

    @Test
    void hashesAreKeptAndTheReasonGivenWhenTheReSimulationDiffers() throws IOException {
        Path old = oldHashes(150);
        TraceUpgrade.Result result = TraceUpgrade.upgrade(old, dir.resolve("v2.mcap"));
        assertTrue(result.hashes().startsWith("hashes of an unnamed state-hash definition kept, hash_version unchanged:"
                + " they cannot be recomputed, the re-simulation differs (first divergence at update 150"), result.hashes());
        Trace upgraded = TraceReader.read(result.file());
        assertEquals(0, upgraded.hashDefinition());
        assertEquals(~TraceReader.read(recorded).states().get(1L).hash(), upgraded.states().get(1L).hash());
    }

    /**
     * The recorded trace without {@code hash_version}, every state and keyframe hash inverted (as
     * if made by another definition) and, when {@code changed} is not 0, the first body's x of
     * that update's state one ulp off.
     */
    private Path oldHashes(long changed) throws IOException {
        return OlderHashes.copy(recorded, dir.resolve("old-" + changed + ".mcap"), (topic, data) -> edited(data, changed));
    }

    private static byte[] edited(byte[] data, long changed) {
        try {
            ObjectNode node = (ObjectNode) JSON.readTree(data);
            node.put("hash", DoubleBits.hex64(~DoubleBits.parse64(node.get("hash").asText(), "hash")));
            if (node.get("world") instanceof ObjectNode world) {
                world.put("stateHash", node.get("hash").asText());
            }
            if (node.get("update").asLong() == changed && node.has("bodies")) {
                ObjectNode body = (ObjectNode) node.get("bodies").get(0);
                double x = Double.longBitsToDouble(DoubleBits.parse64(body.get("xBits").asText(), "xBits"));
                body.put("xBits", DoubleBits.hex64(Double.doubleToRawLongBits(Math.nextUp(x))));
            }
            return JSON.writeValueAsBytes(node);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @Test
    void aTraceOfThisDefinitionKeepsItsHashesWithoutSimulating() throws IOException {
        TraceUpgrade.Result result = TraceUpgrade.upgrade(recorded, dir.resolve("v2.mcap"));
        assertEquals("hashes of state-hash definition " + StateHash.DEFINITION + ", as recorded", result.hashes());
        assertNotEquals(0, TraceReader.read(result.file()).hashDefinition());
    }
}
