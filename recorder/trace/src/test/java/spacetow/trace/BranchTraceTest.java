package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.files.OutputFile;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;
import spacetow.mcap.ReadOptions;
import spacetow.trace.diff.DiffReport;
import spacetow.trace.diff.TraceDiff;
import spacetow.trace.diff.Tolerance;

/**
 * {@code record --from-trace}: level 1 flown by its "complete" script for {@value #PARENT_UPDATES}
 * updates, then continued from update {@value #AT} (150 updates after the keyframe of 500) with the
 * "crash" script. The branch must hold exactly the states of one run that took the parent's inputs
 * up to {@value #AT} and the new ones after, bit for bit, and read like any other trace.
 */
class BranchTraceTest {
    private static final long PARENT_UPDATES = 800;
    private static final long AT = 650;

    @TempDir
    static Path dir;

    private static Path parentFile;
    private static Trace parent;
    private static Path branchFile;
    private static Trace branch;
    private static InputScript crash;
    private static RunInfo run;

    @BeforeAll
    static void record() throws IOException {
        Path complete = TraceFiles.script(1, "complete");
        Path crashFile = TraceFiles.script(1, "crash");
        InputScript script = TraceFiles.script(complete);
        crash = TraceFiles.script(crashFile);
        run = Runs.level(1, "level1-complete.txt", TraceFiles.read(complete), Map.of(), Runs.DEFAULT_SEED);
        parentFile = dir.resolve("parent.mcap");
        Recorder.record(run, script.frames(), PARENT_UPDATES, RecordingOptions.defaults(), parentFile);
        parent = TraceReader.read(parentFile);
        branchFile = dir.resolve("branch.mcap");
        branch = TraceReader.read(branched(parent, parentFile, AT, branchFile));
    }

    private static Path branched(Trace from, Path file, long at, Path out) throws IOException {
        Branch b = Branch.of(from, file, at, "level1-crash.txt", TraceFiles.read(TraceFiles.script(1, "crash")));
        try (OutputFile claimed = OutputFile.claim(out, true, List.of())) {
            Recorder.record(b, crash.frames(), RecordingOptions.defaults(), claimed, k -> {
            }, Recorder.NEVER);
        }
        return out;
    }

    @Test
    void theBranchStartsWithAKeyframeAndNamesItsParent() throws IOException {
        assertEquals(AT + 1, branch.firstUpdate());
        assertEquals(AT, branch.keyframes().firstKey());
        assertEquals(AT + crash.size(), branch.updates());
        assertEquals(AT + 1, branch.states().firstKey());
        Parent named = branch.run().parent();
        assertEquals(new Parent("parent.mcap", Sha256.hex(Files.readAllBytes(parentFile)), AT,
                parent.states().get(AT).hash()), named);
        assertEquals("650", branch.runMetadata().get("parent_update"));
        assertEquals(DoubleBits.hex64(parent.states().get(AT).hash()), branch.runMetadata().get("parent_state_hash"));
        assertEquals("level1-crash.txt", branch.run().inputSource());
        assertEquals(parent.states().get(AT).hash(), DoubleBits.parse64(branch.keyframes().get(AT).path("hash").asText(), "hash"));
    }

    @Test
    void theBranchHoldsTheStatesOfOneRunWithTheParentsInputsThenTheNewOnes() throws IOException {
        List<InputFrame> frames = new ArrayList<>(parent.inputs().subList(0, (int) AT));
        frames.addAll(crash.frames());
        Path whole = dir.resolve("whole.mcap");
        Recorder.record(run, frames, frames.size(), RecordingOptions.defaults(), whole);
        Trace one = TraceReader.read(whole);
        for (long k = AT + 1; k <= branch.updates(); k++) {
            assertEquals(one.states().get(k), branch.states().get(k), "update " + k);
            assertEquals(one.events().get(k), branch.events().get(k), "events of update " + k);
        }
    }

    @Test
    void aBranchReplaysFromItsKeyframeAndResumesFromLaterOnes() throws IOException {
        ReplayResult full = new Replayer(branch).replay();
        assertNull(full.divergence(), () -> full.divergence().describe());
        assertEquals(AT, full.resumedFrom());
        assertEquals(crash.size(), full.statesCompared());
        for (long from : new long[] {AT + 1, 700, 1000}) {
            Trace part = TraceReader.readFrom(branchFile, ReadOptions.defaults(), from);
            assertNotNull(part, "from " + from);
            ReplayResult r = new Replayer(part).replay(from);
            assertNull(r.divergence(), () -> "from " + from + ": " + r.divergence().describe());
            assertEquals(from >= 1000 ? 1000 : AT, r.resumedFrom(), "from " + from);
        }
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new Replayer(branch).replay(AT));
        assertEquals("--from must be an update from 651 to " + branch.updates() + " but was 650", e.getMessage());
    }

    @Test
    void diffLinesTheBranchUpWithItsParentByAbsoluteUpdate() {
        DiffReport r = TraceDiff.compare(parent, branch, Tolerance.exact(), "parent", "branch");
        assertEquals(PARENT_UPDATES - AT, r.comparedStates());
        assertEquals(AT + 1, r.firstDivergentUpdate());
        assertEquals(AT + 1, r.first().update());
    }

    @Test
    void aParentWithoutKeyframesIsReSimulatedFromTheStart() throws IOException {
        Path bare = dir.resolve("bare.mcap");
        Recorder.record(run, parent.inputs(), PARENT_UPDATES, RecordingOptions.defaults().withKeyframeEvery(0), bare);
        Trace other = TraceReader.read(branched(TraceReader.read(bare), bare, AT, dir.resolve("from-bare.mcap")));
        assertEquals(branch.states(), other.states());
    }

    @Test
    void aBranchOfABranchStartsNoEarlierThanItsParent() throws IOException {
        Trace twice = TraceReader.read(branched(branch, branchFile, 800, dir.resolve("twice.mcap")));
        assertEquals(801, twice.firstUpdate());
        assertNull(new Replayer(twice).replay().divergence());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> Branch.of(branch, branchFile, AT - 1, "x.txt", ""));
        assertEquals("--at must be an update from 650 to " + branch.updates() + " (the trace's length) but was 649",
                e.getMessage());
    }

    @Test
    void anUpdateBeyondTheParentOrASceneParentIsRefused() throws IOException {
        IllegalArgumentException beyond = assertThrows(IllegalArgumentException.class,
                () -> Branch.of(parent, parentFile, PARENT_UPDATES + 1, "x.txt", ""));
        assertEquals("--at must be an update from 1 to 800 (the trace's length) but was 801", beyond.getMessage());
        Path scene = dir.resolve("scene.mcap");
        Recorder.record(TraceFiles.pendulum(), List.of(), 20, RecordingOptions.defaults(), scene);
        IllegalArgumentException notGame = assertThrows(IllegalArgumentException.class,
                () -> Branch.of(TraceReader.read(scene), scene, 10, "x.txt", ""));
        assertTrue(notGame.getMessage().startsWith("is a scene trace, expected a game trace"), notGame.getMessage());
    }
}
