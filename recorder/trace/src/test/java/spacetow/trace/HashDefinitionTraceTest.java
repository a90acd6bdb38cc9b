package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import crappy.world.StateHash;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.NavigableMap;
import java.util.TreeMap;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.InputScript;
import spacetow.trace.diff.Tolerance;
import spacetow.trace.diff.TraceDiff;

/**
 * A trace whose hashes were made by another state-hash definition (metadata {@code hash_version})
 * replays and diffs by its states' bits, says so in one line, and still finds a real divergence.
 */
class HashDefinitionTraceTest {
    @TempDir
    Path dir;

    private Trace recorded;
    private Path file;

    @BeforeEach
    void record() throws IOException {
        Path scriptFile = TraceFiles.script(1, "crash");
        InputScript script = TraceFiles.script(scriptFile);
        RunInfo run = Runs.level(1, scriptFile.getFileName().toString(), TraceFiles.read(scriptFile), Map.of(), 1);
        file = dir.resolve("l1.mcap");
        Recorder.record(run, script.frames(), 300, RecordingOptions.defaults().withKeyframeEvery(100), file);
        recorded = TraceReader.read(file);
    }

    @Test
    void aTraceRecordsThisEnginesHashDefinition() {
        assertEquals(Integer.toString(StateHash.DEFINITION), recorded.runMetadata().get(TraceFormat.HASH_VERSION));
        assertEquals(StateHash.DEFINITION, recorded.hashDefinition());
        assertNull(new Replayer(recorded).replay().hashNote());
    }

    @Test
    void hashesOfAnotherDefinitionAreNotComparedAndTheReplaySaysSo() {
        Trace old = withHashes(recorded, "1", 0, 0);
        ReplayResult result = new Replayer(old).replay();
        assertNull(result.divergence(), () -> result.divergence().describe());
        assertEquals(300, result.statesCompared());
        assertEquals("recorded with state-hash definition 1, this engine hashes with definition " + StateHash.DEFINITION
                + ": states compared by their bits, hashes not compared", result.hashNote());
    }

    @Test
    void aTraceThatDoesNotNameItsDefinitionIsComparedByBitsAndNotedWhenItsHashesDiffer() {
        ReplayResult result = new Replayer(withHashes(recorded, null, 0, 0)).replay();
        assertNull(result.divergence(), () -> result.divergence().describe());
        assertNotNull(result.hashNote());
        assertTrue(result.hashNote().startsWith("no hash_version in its metadata"), result.hashNote());
        assertNull(new Replayer(withHashes(recorded, null, 0, -1)).replay().hashNote(),
                "hashes that agree give no note");
    }

    @Test
    void aChangedBitStillDivergesUnderAnotherDefinition() {
        Trace old = withHashes(recorded, "1", 150, 0);
        ReplayResult result = new Replayer(old).replay();
        assertNotNull(result.divergence());
        assertEquals(150, result.divergence().update());
        assertEquals("x", result.divergence().field());
    }

    @Test
    void aBranchChecksAParentOfAnotherDefinitionByItsStatesBits() throws IOException {
        Branch branch = Branch.of(withHashes(recorded, "1", 0, 0), file, 150, "other.txt", "");
        assertEquals(150, branch.run().parent().update());
        IllegalArgumentException e = org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class,
                () -> Branch.of(withHashes(recorded, "1", 120, 0), file, 150, "other.txt", ""));
        assertTrue(e.getMessage().startsWith("does not replay up to update 150: at update 120 body "), e.getMessage());
    }

    @Test
    void diffOfTwoDefinitionsComparesStatesAndNotesTheVersionOnly() {
        assertTrue(TraceDiff.compare(recorded, withHashes(recorded, "1", 0, 0), Tolerance.exact(), "a", "b").same());
        assertTrue(!TraceDiff.compare(recorded, withHashes(recorded, "1", 120, 0), Tolerance.exact(), "a", "b").same());
    }

    /**
     * {@code trace} with {@code hash_version} set to {@code version} (absent when null), every
     * state and keyframe hash replaced by another (unless {@code keep} is -1) and, when
     * {@code changed} is not 0, the first body's x at that update one ulp off.
     */
    private static Trace withHashes(Trace trace, String version, long changed, int keep) {
        Map<String, String> metadata = new TreeMap<>(trace.runMetadata());
        if (version == null) {
            metadata.remove(TraceFormat.HASH_VERSION);
        } else {
            metadata.put(TraceFormat.HASH_VERSION, version);
        }
        NavigableMap<Long, StateRecord> states = new TreeMap<>();
        for (StateRecord s : trace.states().values()) {
            List<BodyRow> bodies = new ArrayList<>(s.bodies());
            if (s.update() == changed) {
                BodyRow b = bodies.get(0);
                double[] values = new double[BodyField.values().length];
                for (BodyField field : BodyField.values()) {
                    values[field.ordinal()] = b.value(field);
                }
                values[BodyField.X.ordinal()] = Math.nextUp(values[BodyField.X.ordinal()]);
                bodies.set(0, new BodyRow(b.id(), b.role(), b.type(), values));
            }
            states.put(s.update(), new StateRecord(s.update(), keep == -1 ? s.hash() : ~s.hash(), bodies));
        }
        NavigableMap<Long, JsonNode> keyframes = new TreeMap<>();
        for (Map.Entry<Long, JsonNode> e : trace.keyframes().entrySet()) {
            ObjectNode k = e.getValue().deepCopy();
            if (keep != -1) {
                k.put("hash", "0123456789abcdef");
                ((ObjectNode) k.get("world")).put("stateHash", "0123456789abcdef");
            }
            keyframes.put(e.getKey(), k);
        }
        return new Trace(trace.run(), metadata, trace.environment(), trace.inputs(), states, trace.events(), keyframes,
                trace.updates(), trace.stateEvery(), trace.keyframeEvery(), trace.contacts());
    }
}
