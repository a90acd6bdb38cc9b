package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import crappy.math.Vec2;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.TreeMap;
import java.util.function.UnaryOperator;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.InputScript;
import spacetow.level.LevelDef;
import spacetow.level.Pose;
import spacetow.mcap.ReadOptions;

/** Every level's fixture scripts (fixtures/inputs/levelN-*.txt) recorded, replayed and checked. */
class LevelTraceTest {
    private static final int LEVELS = 3;

    @TempDir
    Path dir;

    private record Recorded(RunInfo run, InputScript script, Path file, Trace trace) {
    }

    private Recorded record(int level, Path scriptFile, String name, RecordingOptions options) throws IOException {
        InputScript script = TraceFiles.script(scriptFile);
        RunInfo run = Runs.level(level, scriptFile.getFileName().toString(), TraceFiles.read(scriptFile), Map.of(), 42);
        Path out = dir.resolve(name + ".mcap");
        Recorder.record(run, script.frames(), script.size(), options, out);
        return new Recorded(run, script, out, TraceReader.read(out));
    }

    @TestFactory
    Stream<DynamicTest> everyFixtureScriptReplaysWithZeroDivergences() {
        List<DynamicTest> tests = new ArrayList<>();
        for (int level = 1; level <= LEVELS; level++) {
            List<Path> scripts = TraceFiles.scripts(level);
            assertFalse(scripts.isEmpty(), "no fixture scripts for level " + level);
            for (Path script : scripts) {
                int n = level;
                String name = script.getFileName().toString();
                tests.add(DynamicTest.dynamicTest(name, () -> {
                    Recorded r = record(n, script, name, RecordingOptions.defaults());
                    assertEquals(r.script().size(), r.trace().updates());
                    ReplayResult result = new Replayer(r.trace()).replay();
                    assertNull(result.divergence(), () -> result.divergence().describe());
                    assertEquals(r.script().size(), result.statesCompared());
                }));
            }
        }
        return tests.stream();
    }

    /**
     * Format 2 closes chunks by wall time too, so two recordings may cut their chunks differently
     * but hold the same messages; with chunks closed by size alone (and in format 1) the files
     * are byte-identical.
     */
    @TestFactory
    Stream<DynamicTest> recordingTwiceGivesTheSameMessagesAndTheSameHashesAsNoRecording() {
        List<DynamicTest> tests = new ArrayList<>();
        for (int level = 1; level <= LEVELS; level++) {
            int n = level;
            Path script = TraceFiles.script(level, "lose");
            tests.add(DynamicTest.dynamicTest("level " + level + " " + script.getFileName(), () -> {
                RecordingOptions options = RecordingOptions.defaults().withFoxglove(true);
                Recorded a = record(n, script, "a", options);
                Recorded b = record(n, script, "b", options);
                assertEquals(TraceFiles.messages(a.file()), TraceFiles.messages(b.file()));
                RecordingOptions bySize = options.withFlush(options.chunkBytes(), 1e6);
                assertArrayEquals(Files.readAllBytes(record(n, script, "c", bySize).file()),
                        Files.readAllBytes(record(n, script, "d", bySize).file()));
                RecordingOptions v1 = options.withFormatVersion(TraceFormat.VERSION_1);
                assertArrayEquals(Files.readAllBytes(record(n, script, "e", v1).file()),
                        Files.readAllBytes(record(n, script, "f", v1).file()));
                Simulation plain = Simulations.build(a.run());
                for (int k = 1; k <= a.script().size(); k++) {
                    plain.step(a.script().frame(k - 1));
                    assertEquals(a.trace().states().get((long) k).hash(), plain.stateHash(), "update " + k);
                }
            }));
        }
        return tests.stream();
    }

    @TestFactory
    Stream<DynamicTest> oneUlpInTheShipStartIsReportedAtTheFirstDifferingUpdate() {
        List<DynamicTest> tests = new ArrayList<>();
        for (int level = 1; level <= LEVELS; level++) {
            int n = level;
            Path script = TraceFiles.script(level, "crash");
            tests.add(DynamicTest.dynamicTest("level " + level, () -> {
                Recorded r = record(n, script, "ulp", RecordingOptions.defaults());
                // y, not x: every level starts the ship at x = 0, and 1 ulp of 0 (4.9e-324) is lost
                // when the engine forms the centre of mass it stores, so it changes nothing at all.
                UnaryOperator<LevelDef> nudge = l -> new LevelDef(l.id(), l.title(), l.scene(), l.walls(),
                        new Pose(new Vec2(l.ship().position().x(), Math.nextUp(l.ship().position().y())),
                                l.ship().angle()),
                        l.payload(), l.finishStart(), l.finishEnd(), l.background(), l.interludes(),
                        l.shipAngularDamping(), l.debris());
                ReplayResult result = new Replayer(r.trace(), UnaryOperator.identity(), nudge).replay();
                Divergence d = result.divergence();
                assertNotNull(d, "a 1-ulp change went unnoticed");
                long firstDiffering = firstDifferingHash(r, nudge);
                assertEquals(firstDiffering, d.update(), d.describe());
                assertTrue(d.body().endsWith("(ship)"), d.describe());
                assertEquals("y", d.field(), d.describe());
            }));
        }
        return tests.stream();
    }

    /** Independently of the replayer: the first update whose hash differs from the trace's. */
    private static long firstDifferingHash(Recorded r, UnaryOperator<LevelDef> hook) {
        Simulation s = Simulations.build(r.run(), UnaryOperator.identity(), hook);
        for (int k = 1; k <= r.script().size(); k++) {
            s.step(r.script().frame(k - 1));
            if (s.stateHash() != r.trace().states().get((long) k).hash()) {
                return k;
            }
        }
        return -1;
    }

    @TestFactory
    Stream<DynamicTest> replayFromFiveSeededRandomUpdatesEqualsTheFullReplay() {
        List<DynamicTest> tests = new ArrayList<>();
        for (int level = 1; level <= LEVELS; level++) {
            int n = level;
            // The tow-then-lose scripts: rope, contacts, crash and debris all happen in them.
            Path script = TraceFiles.script(level, "lose");
            tests.add(DynamicTest.dynamicTest("level " + level, () -> {
                Recorded r = record(n, script, "from", RecordingOptions.defaults().withKeyframeEvery(200));
                ReplayResult full = new Replayer(r.trace()).replay();
                Random random = new Random(1000 + n);
                long updates = r.trace().updates();
                for (int i = 0; i < 5; i++) {
                    long from = 1 + random.nextInt((int) updates);
                    ReplayResult part = new Replayer(r.trace()).replay(from);
                    assertNull(part.divergence(), () -> part.divergence().describe());
                    // Resumed at the keyframe at or before --from (every 200 updates), not re-simulated from update 1.
                    long keyframe = from / 200 * 200;
                    assertEquals(keyframe, part.resumedFrom(), "from " + from);
                    assertEquals(updates - keyframe, part.updatesSimulated(), "from " + from);
                    for (long k = from; k <= updates; k++) {
                        assertEquals(full.hashes()[(int) k], part.hashes()[(int) k], "from " + from + ", update " + k);
                    }
                    assertSameFromTheKeyframeOn(r.file(), from, keyframe, part);
                }
            }));
        }
        return tests.stream();
    }

    /**
     * The trace read from the keyframe on ({@link TraceReader#readFrom}, what {@code replay --from}
     * reads) holds no message before the keyframe and replays exactly like the whole trace.
     */
    private static void assertSameFromTheKeyframeOn(Path file, long from, long keyframe, ReplayResult whole)
            throws IOException {
        Trace read = TraceReader.readFrom(file, ReadOptions.defaults(), from);
        if (keyframe == 0) {
            assertNull(read, "from " + from + " is before the first keyframe");
            return;
        }
        assertEquals(keyframe, read.keyframes().firstKey(), "from " + from);
        assertTrue(read.states().firstKey() >= keyframe, "from " + from);
        assertThrows(IllegalStateException.class, () -> read.inputs().get((int) keyframe - 2));
        ReplayResult part = new Replayer(read).replay(from);
        assertNull(part.divergence(), () -> part.divergence().describe());
        assertEquals(whole.statesCompared(), part.statesCompared(), "from " + from);
        for (long k = from; k <= read.updates(); k++) {
            assertEquals(whole.hashes()[(int) k], part.hashes()[(int) k], "from " + from + ", update " + k);
        }
    }

    /** Keyframes written before they held the game session's state still replay: from update 1, each checked on the way. */
    @TestFactory
    Stream<DynamicTest> gameKeyframesWithoutSessionStateAreCheckedFromTheStart() throws IOException {
        Recorded r = record(1, TraceFiles.script(1, "lose"), "old", RecordingOptions.defaults().withKeyframeEvery(200));
        Trace trace = r.trace();
        TreeMap<Long, JsonNode> keyframes = new TreeMap<>();
        for (Map.Entry<Long, JsonNode> e : trace.keyframes().entrySet()) {
            assertTrue(e.getValue().has("session"), "keyframe " + e.getKey() + " of a game trace has no session");
            ObjectNode old = e.getValue().deepCopy();
            old.remove("session");
            keyframes.put(e.getKey(), old);
        }
        Trace older = new Trace(trace.run(), trace.runMetadata(), trace.environment(), trace.inputs(), trace.states(),
                trace.events(), keyframes, trace.updates(), trace.stateEvery(), trace.keyframeEvery());
        return Stream.of(DynamicTest.dynamicTest("replay --from 950", () -> {
            ReplayResult result = new Replayer(older).replay(950);
            assertNull(result.divergence(), () -> result.divergence().describe());
            assertEquals(0, result.resumedFrom());
            assertEquals(trace.updates(), result.updatesSimulated());
        }), DynamicTest.dynamicTest("a changed session value is a keyframe divergence", () -> {
            TreeMap<Long, JsonNode> changed = new TreeMap<>(trace.keyframes());
            ObjectNode k400 = trace.keyframes().get(400L).deepCopy();
            ((ObjectNode) k400.get("session")).put("shipFrozen", !k400.get("session").get("shipFrozen").asBoolean());
            changed.put(400L, k400);
            Trace bad = new Trace(trace.run(), trace.runMetadata(), trace.environment(), trace.inputs(), trace.states(),
                    trace.events(), changed, trace.updates(), trace.stateEvery(), trace.keyframeEvery());
            ReplayResult result = new Replayer(bad).replay();
            assertNotNull(result.divergence());
            assertEquals(400, result.divergence().update());
            assertEquals("keyframe session.shipFrozen", result.divergence().field());
        }));
    }
}
