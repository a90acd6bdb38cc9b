package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.math.Vec2;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.UnaryOperator;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.level.BodyDef;
import spacetow.level.SceneDef;

class SceneTraceTest {
    private static final long UPDATES = 300;

    @TempDir
    Path dir;

    private Path record(RecordingOptions options) throws IOException {
        Path out = dir.resolve("pendulum-" + options.stateEvery() + "-" + options.keyframeEvery() + ".mcap");
        Recorder.record(TraceFiles.pendulum(), List.of(), UPDATES, options, out);
        return out;
    }

    @Test
    void recordedSceneReplaysWithoutDivergence() throws IOException {
        Trace trace = TraceReader.read(record(RecordingOptions.defaults().withKeyframeEvery(100)));
        assertEquals(UPDATES, trace.updates());
        assertEquals(UPDATES, trace.states().size());
        assertEquals(3, trace.keyframes().size());
        ReplayResult result = new Replayer(trace).replay();
        assertNull(result.divergence(), () -> result.divergence().describe());
        assertEquals(UPDATES, result.statesCompared());
    }

    /** With chunks closed by size alone: the wall-time flush is the only thing that may cut them differently. */
    @Test
    void recordingTwiceGivesTheSameBytes() throws IOException {
        RecordingOptions options = RecordingOptions.defaults().withFoxglove(true).withKeyframeEvery(50)
                .withFlush(RecordingOptions.DEFAULT_CHUNK_BYTES, 1e6);
        Path first = record(options);
        byte[] a = Files.readAllBytes(first);
        Files.delete(first);
        byte[] b = Files.readAllBytes(record(options));
        assertArrayEquals(a, b);
    }

    @Test
    void recordingDoesNotChangeTheStates() throws IOException {
        Simulation plain = Simulations.build(TraceFiles.pendulum());
        long[] without = new long[(int) UPDATES + 1];
        for (int k = 1; k <= UPDATES; k++) {
            plain.step(spacetow.input.InputFrame.NONE);
            without[k] = plain.stateHash();
        }
        Trace trace = TraceReader.read(record(RecordingOptions.defaults().withFoxglove(true).withKeyframeEvery(7)));
        for (int k = 1; k <= UPDATES; k++) {
            assertEquals(without[k], trace.states().get((long) k).hash(), "update " + k);
        }
    }

    @Test
    void oneUlpInAStartCoordinateIsReportedAtTheFirstDifferingUpdateWithBodyAndField() throws IOException {
        Trace trace = TraceReader.read(record(RecordingOptions.defaults()));
        UnaryOperator<SceneDef> nudgeBobX = scene -> {
            List<BodyDef> bodies = new ArrayList<>(scene.bodies());
            BodyDef bob = bodies.get(1);
            Vec2 p = bob.position();
            bodies.set(1, new BodyDef(bob.name(), bob.type(), new Vec2(Math.nextUp(p.x()), p.y()), bob.angle(),
                    bob.velocity(), bob.angularVelocity(), bob.shape(), bob.density(), bob.friction(),
                    bob.restitution(), bob.tags(), bob.canCollideWith(), bob.intangible(), bob.frozenPosition(),
                    bob.frozenRotation(), bob.mass(), bob.inertia(), bob.script()));
            return new SceneDef(scene.name(), scene.world(), bodies, scene.connectors(), scene.joints());
        };
        ReplayResult result = new Replayer(trace, nudgeBobX, UnaryOperator.identity()).replay();
        Divergence d = result.divergence();
        assertNotNull(d);
        assertEquals(1, d.update());
        assertEquals("1 (bob)", d.body());
        assertTrue(d.describe().startsWith("first divergence at update 1, body 1 (bob), field "), d.describe());
        assertTrue(d.expected().startsWith("0x") && d.actual().startsWith("0x"), d.describe());
    }

    @Test
    void replayFromAnUpdateResumesAtTheKeyframeAndMatchesTheFullReplay() throws IOException {
        Trace trace = TraceReader.read(record(RecordingOptions.defaults().withKeyframeEvery(64)));
        ReplayResult full = new Replayer(trace).replay();
        java.util.Random random = new java.util.Random(6);
        for (int i = 0; i < 5; i++) {
            long from = 1 + random.nextInt((int) UPDATES);
            ReplayResult part = new Replayer(trace).replay(from);
            assertNull(part.divergence(), () -> part.divergence().describe());
            assertEquals(from / 64 * 64, part.resumedFrom(), "from " + from);
            for (long k = from; k <= UPDATES; k++) {
                assertEquals(full.hashes()[(int) k], part.hashes()[(int) k], "from " + from + ", update " + k);
            }
        }
    }

    /** The natural length measured when the connector first joined is kept, not measured again at the keyframe. */
    @Test
    void aConnectorWithAnImplicitLengthResumesExactly() throws IOException {
        String text = TraceFiles.read(TraceFiles.root().resolve("fixtures/scenes/pendulum.json"));
        assertTrue(text.contains("\"naturalLength\": 2.0, "), "pendulum.json gives its rope length");
        RunInfo run = Runs.scene("pendulum-implicit.json", text.replace("\"naturalLength\": 2.0, ", ""), java.util.Map.of());
        Path out = dir.resolve("implicit.mcap");
        Recorder.record(run, List.of(), 120, RecordingOptions.defaults().withKeyframeEvery(40), out);
        Trace trace = TraceReader.read(out);
        ReplayResult part = new Replayer(trace).replay(95);
        assertNull(part.divergence(), () -> part.divergence().describe());
        assertEquals(80, part.resumedFrom());
    }

    @Test
    void everyNthStateIsRecordedPlusTheLast() throws IOException {
        Trace trace = TraceReader.read(record(RecordingOptions.defaults().withStateEvery(7)));
        assertEquals(UPDATES / 7 + 1, trace.states().size());
        assertTrue(trace.states().containsKey(UPDATES));
        assertNull(new Replayer(trace).replay().divergence());
    }

    @Test
    void keyframeDifferencesAreNamedByTheirPath() {
        com.fasterxml.jackson.databind.JsonNode a = TraceJson.parse(
                "{\"bodies\":[{\"id\":1,\"vxBits\":\"3ff0000000000000\"}],\"contacts\":[]}".getBytes(), "a");
        com.fasterxml.jackson.databind.JsonNode b = TraceJson.parse(
                "{\"bodies\":[{\"id\":1,\"vxBits\":\"3ff0000000000001\"}],\"contacts\":[]}".getBytes(), "b");
        assertEquals("world.bodies[0].vxBits", JsonPaths.firstDifference("world", a, b));
        assertNull(JsonPaths.firstDifference("world", a, a));
    }
}
