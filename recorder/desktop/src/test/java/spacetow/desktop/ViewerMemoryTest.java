package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import crappy.dynamics.BodyType;
import crappy.world.BodySnapshot;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import spacetow.input.InputScript;
import spacetow.mcap.Compression;
import spacetow.mcap.McapIndexedReader;
import spacetow.mcap.ReadOptions;
import spacetow.trace.BodyRow;
import spacetow.trace.Recorder;
import spacetow.trace.RecordingOptions;
import spacetow.trace.Runs;
import spacetow.trace.StateRecord;
import spacetow.trace.TraceHeader;
import spacetow.trace.TraceRanges;

/**
 * The viewer's model takes a bounded amount of memory whatever the size of the trace: in a child JVM
 * whose heap is well below the trace's decompressed size (a whole read needs several times that
 * size), a trace of level 1 with {@value #BODIES} extra boxes in free flight (no gravity, every value
 * changing every update), written uncompressed, is opened and seeked to its start, middle and end,
 * and every body of the state shown there equals the recorded one bit for bit. Once with a keyframe
 * every 500 updates, once without keyframes (re-simulated from the start, read a window at a time
 * all the same).
 *
 * <p>A window ends at the update where the bytes it decoded pass its budget, not where the file's
 * average bytes per update say it would: a trace whose bytes lie in one stretch of updates
 * ({@link BurstTraces}, 64 MiB in 64 updates) is played across the stretch and seeked into in a
 * heap smaller than the stretch, indexed and unindexed, showing the recorded states.
 */
class ViewerMemoryTest {
    /** The child's heap: the trace must be well above it. */
    private static final int HEAP_MB = 16;
    /** Boxes and updates: 80 boxes for 6000 updates make a trace of about 35 MB. */
    private static final int BODIES = 80;
    private static final int UPDATES = 6000;

    /** The child's heap for the burst: below the 64 MiB of the stretch, which one window of the trace's average span holds whole. */
    private static final int BURST_HEAP_MB = 32;

    @TempDir
    static Path dir;
    /** The level file the traces are recorded from. */
    private static Path level;

    @BeforeAll
    static void writeLevel() throws IOException {
        level = Files.writeString(dir.resolve("crowded.json"), level(), StandardCharsets.UTF_8);
    }

    @ParameterizedTest(name = "keyframe every {0}")
    @ValueSource(ints = {500, 0})
    void seeksInASmallHeapShowTheRecordedStates(int keyframeEvery) throws Exception {
        Path trace = record(keyframeEvery);
        assertTrue(BurstTraces.decompressedBytes(trace) > 2L * HEAP_MB << 20, "the trace is bigger than twice the child's heap");
        List<Long> targets = List.of(1L, (long) UPDATES / 2, (long) UPDATES);
        ChildJvm.Result child = ChildJvm.run(null, List.of("-Xmx" + HEAP_MB + "m", "-Djava.awt.headless=true"),
                Seeks.class.getName(), 120, trace.toString(), targets.toString().replaceAll("[\\[\\] ]", ""));
        assertEquals(0, child.exitCode(), child.output());
        assertEquals(recordedStates(trace, targets), List.of(child.output().strip().split("\n")));
    }

    /**
     * Seeks to before the stretch, plays across it update by update, seeks to the end and back
     * into the stretch (resuming at the keyframe before it).
     */
    @ParameterizedTest(name = "indexed {0}")
    @ValueSource(booleans = {true, false})
    void aBurstOfLargeMessagesInAStretchIsReadWithinTheBudget(boolean indexed) throws Exception {
        Path trace = BurstTraces.write(dir, indexed);
        assertTrue(BurstTraces.decompressedBytes(trace) > 2L * BURST_HEAP_MB << 20,
                "the stretch is twice the child's heap");
        long before = BurstTraces.BURST_FIRST - 5;
        long after = BurstTraces.BURST_LAST + 5;
        long into = (BurstTraces.BURST_FIRST + BurstTraces.BURST_LAST) / 2;
        ChildJvm.Result child = ChildJvm.run(null, List.of("-Xmx" + BURST_HEAP_MB + "m", "-Djava.awt.headless=true"),
                Seeks.class.getName(), 120, trace.toString(),
                before + ",p" + after + "," + BurstTraces.UPDATES + "," + into);
        assertEquals(0, child.exitCode(), child.output());
        List<Long> shown = new ArrayList<>();
        for (long update = before; update <= after; update++) {
            shown.add(update);
        }
        shown.addAll(List.of((long) BurstTraces.UPDATES, into));
        assertEquals(recordedStates(trace, shown), List.of(child.output().strip().split("\n")));
    }

    /** The recorded states of {@code updates}, each as {@link #recorded} prints it. */
    private static List<String> recordedStates(Path trace, List<Long> updates) throws IOException {
        List<String> states = new ArrayList<>();
        try (McapIndexedReader reader = McapIndexedReader.open(trace)) {
            TraceHeader header = TraceRanges.header(reader);
            for (long update : updates) {
                states.add(recorded(TraceRanges.read(reader, header, update, update).state(update)));
            }
        }
        return states;
    }

    private static Path record(int keyframeEvery) throws IOException {
        String script = UPDATES + " none\n";
        Path out = dir.resolve("crowded-" + keyframeEvery + ".mcap");
        Recorder.record(Runs.levelFile("crowded.json", Files.readString(level), "idle.txt", script, Map.of(), 0),
                InputScript.parse("idle.txt", script).frames(), UPDATES, RecordingOptions.defaults()
                        .withKeyframeEvery(keyframeEvery).withCompression(Compression.NONE), out);
        return out;
    }

    /** A recorded state as the child prints the state it shows: the update, then each body's id and values' bits. */
    private static String recorded(StateRecord state) {
        StringBuilder line = new StringBuilder("update " + state.update() + ":");
        for (BodyRow row : state.bodies()) {
            line.append(' ').append(row.id());
            for (double value : row.values()) {
                line.append(':').append(Long.toHexString(Double.doubleToRawLongBits(value)));
            }
        }
        return line.toString();
    }

    /** Level 1 with {@value #BODIES} boxes far from the cave, each with its own velocity and spin, and no gravity. */
    private static String level() throws IOException {
        ObjectMapper json = new ObjectMapper();
        ObjectNode level;
        try (InputStream in = ViewerMemoryTest.class.getResourceAsStream("/spacetow/levels/level1.json")) {
            level = (ObjectNode) json.readTree(in);
        }
        ((ObjectNode) level.get("world")).putArray("gravity").add(0.0).add(0.0);
        ArrayNode bodies = level.putArray("bodies");
        for (int i = 0; i < BODIES; i++) {
            ObjectNode box = bodies.addObject().put("name", "box" + i).put("type", "dynamic");
            box.putArray("position").add(100 + (i % 20) * 10.0).add(100 + (i / 20) * 10.0);
            box.putArray("velocity").add(0.1 + 0.01 * i).add(-0.2 + 0.003 * i);
            box.put("angularVelocity", 0.5 + 0.01 * i);
            box.putObject("shape").put("kind", "box").put("halfWidth", 0.4).put("halfHeight", 0.3);
        }
        return json.writeValueAsString(level);
    }

    /**
     * The child: opens {@code TRACE} as the viewer does, seeks to each of {@code TARGETS}
     * (comma-separated; {@code pN} plays on to update N one step at a time, showing each) and prints
     * the dynamic and kinematic bodies of each state shown as {@link #recorded} prints a recorded
     * state.
     */
    static final class Seeks {
        public static void main(String[] args) throws IOException {
            try (TraceWindows windows = TraceWindows.open(Path.of(args[0]), ReadOptions.defaults())) {
                TracePlayback playback = new TracePlayback(windows);
                for (String target : args[1].split(",")) {
                    if (target.startsWith("p")) {
                        for (long end = Long.parseLong(target.substring(1)); playback.position() < end;) {
                            playback.step();
                            System.out.println(shown(playback.frame("")));
                        }
                    } else {
                        playback.seek(Long.parseLong(target));
                        System.out.println(shown(playback.frame("")));
                    }
                }
                if (playback.divergedAt() != 0) {
                    System.out.println("diverged at update " + playback.divergedAt());
                }
            }
        }

        private static String shown(ViewFrame frame) {
            StringBuilder line = new StringBuilder("update " + frame.update() + ":");
            for (BodySnapshot body : frame.world().bodies()) {
                if (body.type() != BodyType.STATIC) {
                    line.append(' ').append(body.id());
                    for (double value : new double[] {body.x(), body.y(), body.angle(), body.vx(), body.vy(), body.w()}) {
                        line.append(':').append(Long.toHexString(Double.doubleToRawLongBits(value)));
                    }
                }
            }
            return line.toString();
        }
    }
}
