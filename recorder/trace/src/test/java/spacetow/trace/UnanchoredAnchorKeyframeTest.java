package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import crappy.dynamics.WarmStartState;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;

/**
 * The engine's warm-start cache keeps friction anchors for contact points that are not anchored
 * (storage reused from a point that slid or an earlier contact); the solver never reads them, and a
 * world restored from a keyframe does not have them. Keyframe comparisons leave them out, so a
 * replay resumed at a keyframe matches the original run at every later keyframe. The two runs here
 * are the ones where such a leftover first showed as a false divergence.
 */
class UnanchoredAnchorKeyframeTest {
    private static final Map<String, String> SOLVER = Map.of("impulseTiming", "THIS_ITERATION", "velocityPasses", "8",
            "positionPasses", "3");

    @TempDir
    Path dir;

    private Trace record(String script, Map<String, String> config, long seed, int keyframeEvery) throws IOException {
        Path scriptFile = TraceFiles.script(1, script);
        InputScript inputs = TraceFiles.script(scriptFile);
        RunInfo run = Runs.level(1, scriptFile.getFileName().toString(), TraceFiles.read(scriptFile), config, seed);
        Path out = dir.resolve(script + ".mcap");
        Recorder.record(run, inputs.frames(), inputs.size(), RecordingOptions.defaults().withKeyframeEvery(keyframeEvery),
                out);
        return TraceReader.read(out);
    }

    @Test
    void crashWithThisIterationImpulsesReplaysFromUpdate250() throws IOException {
        assertReplaysFrom(record("crash", SOLVER, 1, 100), 250, 200, 300);
    }

    @Test
    void loseWithAKeyframeEveryUpdateReplaysFromUpdate1088() throws IOException {
        assertReplaysFrom(record("lose", Map.of(), 42, 1), 1088, 1088, 1118);
    }

    /** Resumed at {@code keyframe}, a replay from {@code from} matches, past the leftover at {@code leftover}. */
    private static void assertReplaysFrom(Trace trace, long from, long keyframe, long leftover) {
        assertLeftoverAt(trace, leftover);
        ReplayResult result = new Replayer(trace).replay(from);
        assertEquals(keyframe, result.resumedFrom());
        assertNull(result.divergence(), () -> result.divergence().describe());
    }

    /**
     * Engine level: the world restored from the keyframe of update 200 and run to 300 has the
     * original run's state hash and warm-start cache, point for point, except for the anchors of
     * points that are not anchored.
     */
    @Test
    void aRestoredWorldCapturesTheOriginalWarmStartStateUpToUnanchoredAnchors() throws IOException {
        Trace trace = record("crash", SOLVER, 1, 100);
        Simulation original = Simulations.build(trace.run());
        Simulation restored = Simulations.build(trace.run());
        restored.restore(trace.keyframes().get(200L), "keyframe 200");
        for (int k = 1; k <= 300; k++) {
            InputFrame frame = k <= trace.inputs().size() ? trace.inputs().get(k - 1) : InputFrame.NONE;
            original.step(frame);
            if (k > 200) {
                restored.step(frame);
            }
        }
        assertEquals(original.stateHash(), restored.stateHash());
        List<WarmStartState.Point> expected = original.captureWorld().contacts().points();
        List<WarmStartState.Point> actual = restored.captureWorld().contacts().points();
        assertTrue(expected.stream().anyMatch(p -> !p.anchored() && p.anchorAx() != 0.0),
                "the original run's cache keeps an anchor for a point that is not anchored");
        assertEquals(expected.stream().map(UnanchoredAnchorKeyframeTest::meaningful).toList(),
                actual.stream().map(UnanchoredAnchorKeyframeTest::meaningful).toList());
    }

    @Test
    void anAnchoredPointsAnchorsAndTheAnchoredFlagStillCompare() {
        JsonNode world = TraceJson.parse(("{\"contacts\":[{\"anchored\":true,\"anchorAxBits\":\"1\"},"
                + "{\"anchored\":false,\"anchorAxBits\":\"2\"}]}").getBytes(StandardCharsets.UTF_8), "test");
        JsonNode unanchoredChanged = world.deepCopy();
        ((ObjectNode) unanchoredChanged.get("contacts").get(1)).put("anchorAxBits", "0");
        assertNull(KeyframeComparison.firstDifference("world", world, unanchoredChanged));
        JsonNode anchoredChanged = world.deepCopy();
        ((ObjectNode) anchoredChanged.get("contacts").get(0)).put("anchorAxBits", "0");
        assertEquals("world.contacts[0].anchorAxBits", KeyframeComparison.firstDifference("world", world, anchoredChanged));
        JsonNode flagChanged = world.deepCopy();
        ((ObjectNode) flagChanged.get("contacts").get(1)).put("anchored", true);
        assertEquals("world.contacts[1].anchored", KeyframeComparison.firstDifference("world", world, flagChanged));
    }

    private static WarmStartState.Point meaningful(WarmStartState.Point p) {
        return p.anchored() ? p : new WarmStartState.Point(p.pairKey(), p.featureId(), p.normalImpulse(),
                p.tangentImpulse(), false, 0.0, 0.0, 0.0, 0.0);
    }

    /** The recorded keyframe of {@code update} holds an unanchored point with a non-zero anchor. */
    private static void assertLeftoverAt(Trace trace, long update) {
        boolean found = false;
        for (JsonNode p : trace.keyframes().get(update).get("world").get("contacts")) {
            found |= !p.get("anchored").asBoolean() && !p.get("anchorAxBits").asText().equals("0");
        }
        assertTrue(found, "keyframe " + update + " holds a leftover anchor");
    }
}
