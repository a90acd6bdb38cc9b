package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import spacetow.desktop.BurstTraces;

/**
 * {@code verify}, {@code diff}, {@code replay --from}, {@code trace upgrade} and {@code golden
 * verify} walk a trace one chunk at a time: in a child JVM whose heap is well below the trace's
 * decompressed size (a whole read would need several times that size) they succeed and print (and
 * write) what an unconstrained run does. The trace is a scene of bodies in free flight, every
 * value changing every update, written uncompressed in the test's directory; {@code replay --from}
 * seeks through its indexes to the keyframe it resumes at, or, in a copy recorded without
 * keyframes, re-simulates from the start still a window at a time.
 */
class StreamingMemoryTest {
    /** The child's heap. */
    private static final int HEAP_MB = 16;
    private static final int BODIES = 150;
    private static final int UPDATES = 4000;

    @TempDir
    static Path dir;

    /** Updates of the format-1 trace {@code trace upgrade} reads (JSON takes about three times the bytes). */
    private static final int V1_UPDATES = 1500;

    private static Path trace;
    private static Path withoutKeyframes;
    private static Path v1;

    @BeforeAll
    static void recordTrace() throws IOException {
        Path scene = Files.writeString(dir.resolve("flight.json"), scene(), StandardCharsets.UTF_8);
        trace = dir.resolve("flight.mcap");
        CliRun.runOk(new String[] {"sim", scene.toString(), "--updates", Integer.toString(UPDATES), "--compression",
                "none", "--out", trace.toString()});
        withoutKeyframes = dir.resolve("flight-no-keyframes.mcap");
        CliRun.runOk(new String[] {"sim", scene.toString(), "--updates", Integer.toString(UPDATES), "--compression",
                "none", "--keyframe-every", "0", "--out", withoutKeyframes.toString()});
        v1 = dir.resolve("flight-v1.mcap");
        CliRun.runOk(new String[] {"sim", scene.toString(), "--updates", Integer.toString(V1_UPDATES), "--compression",
                "none", "--format-version", "1", "--out", v1.toString()});
    }

    @Test
    void theTraceIsSeveralTimesTheChildsHeap() throws IOException {
        long decompressed = BurstTraces.decompressedBytes(trace);
        assertTrue(decompressed > 2L * HEAP_MB << 20, "decompressed " + decompressed + " bytes");
    }

    @Test
    void verifyWalksTheTraceInASmallHeap() throws Exception {
        assertSameAsUnconstrained("verify", trace.toString());
    }

    @Test
    void diffWalksBothTracesInASmallHeap() throws Exception {
        assertSameAsUnconstrained("diff", trace.toString(), trace.toString());
    }

    /** Early, in the middle, near the end (one update after a keyframe: the most to simulate), and by time. */
    @ParameterizedTest(name = "replay --from {0}")
    @ValueSource(strings = {"600", "2000", "3999", "60s"})
    void replayFromSeeksToItsKeyframeInASmallHeap(String from) throws Exception {
        assertSameAsUnconstrained("replay", trace.toString(), "--from", from);
    }

    @Test
    void replayFromWithNoKeyframeToResumeAtWalksFromTheStartInASmallHeap() throws Exception {
        assertSameAsUnconstrained("replay", withoutKeyframes.toString(), "--from", "3000");
    }

    @Test
    void diffWithEveryReportWalksBothTracesInASmallHeap() throws Exception {
        assertSameAsUnconstrained("diff", trace.toString(), withoutKeyframes.toString(), "--json");
    }

    @Test
    void traceUpgradeConvertsAsItReadsInASmallHeap() throws Exception {
        long decompressed = BurstTraces.decompressedBytes(v1);
        assertTrue(decompressed > 2L * HEAP_MB << 20, "decompressed " + decompressed + " bytes");
        Path free = dir.resolve("upgraded-free.mcap");
        Path small = dir.resolve("upgraded-small.mcap");
        CliRun unconstrained = CliRun.run("trace", "upgrade", v1.toString(), free.toString());
        assertEquals(ExitCode.OK, unconstrained.code(), unconstrained.err());
        String out = runInSmallHeap("trace", "upgrade", v1.toString(), small.toString());
        assertEquals(unconstrained.out().replace(free.toString(), "OUT"), out.replace(small.toString(), "OUT"));
        assertEquals(-1, Files.mismatch(free, small), "the upgraded traces are byte for byte the same");
    }

    @Test
    void goldenVerifyReplaysAndDiffsInASmallHeap() throws Exception {
        Path root = dir.resolve("repo");
        Files.createDirectories(root.resolve("golden"));
        // Level 1 for 6 000 updates: the ship falls, crashes, respawns and then waits. A game trace
        // grows slowly (2.7 MB decompressed) but is held many times over when read whole: such a
        // read does not fit in the child's heap.
        Files.writeString(root.resolve("wait.txt"), "1 up\n400 none\n1 any\n5598 none\n", StandardCharsets.UTF_8);
        Files.writeString(root.resolve("golden").resolve("manifest.json"), "{\"version\": 1, \"recording\": {\"stateEvery\": 1,"
                + " \"keyframeEvery\": 500, \"compression\": \"none\", \"formatVersion\": 2, \"indexed\": false,"
                + " \"chunkBytes\": 1048576, \"flushSeconds\": 3600}, \"entries\": [{\"trace\": \"wait.mcap\", \"level\": 1,"
                + " \"script\": \"wait.txt\", \"config\": {}, \"seed\": 1, \"covers\": \"a long wait\"}]}\n",
                StandardCharsets.UTF_8);
        // Run with an empty environment: golden update refuses to run where CI is set.
        GoldenCli update = GoldenCli.run("golden", "update", "--root", root.toString());
        assertEquals(ExitCode.OK, update.code(), update.out() + update.err());
        String[] verify = {"golden", "verify", "--root", root.toString(), "--ci"};
        CliRun unconstrained = CliRun.run(verify);
        assertEquals(ExitCode.OK, unconstrained.code(), unconstrained.err());
        assertEquals(withoutTimes(unconstrained.out()), withoutTimes(runInSmallHeap(verify)));
    }

    /** Durations differ from run to run, and so does their padding in a right-aligned column. */
    private static String withoutTimes(String out) {
        return out.replaceAll(" *[0-9]+\\.[0-9] s", " #.# s");
    }

    private static void assertSameAsUnconstrained(String... args) throws Exception {
        CliRun unconstrained = CliRun.run(args);
        assertEquals(ExitCode.OK, unconstrained.code(), unconstrained.err());
        assertEquals(unconstrained.out(), runInSmallHeap(args));
    }

    /** What the command prints to stdout in a child JVM of a {@value #HEAP_MB} MB heap; it must exit 0. */
    private static String runInSmallHeap(String... args) throws Exception {
        List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Xmx" + HEAP_MB + "m", "-cp", System.getProperty("java.class.path"), Main.class.getName()));
        command.addAll(List.of(args));
        Path err = Files.createTempFile(dir, args[0], ".err");
        Process p = new ProcessBuilder(command).redirectError(err.toFile()).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), String.join(" ", args) + " did not finish within 120 s");
        assertEquals(ExitCode.OK, p.exitValue(), Files.readString(err));
        return out;
    }

    /** {@value #BODIES} boxes far apart, each with its own velocity and spin, no gravity. */
    private static String scene() {
        StringBuilder bodies = new StringBuilder();
        for (int i = 0; i < BODIES; i++) {
            bodies.append(i == 0 ? "" : ",\n").append(String.format(Locale.ROOT,
                    "{\"name\": \"b%d\", \"type\": \"dynamic\", \"position\": [%.1f, %.1f], \"velocity\": [%.3f, %.3f],"
                            + " \"angularVelocity\": %.2f, \"shape\": {\"kind\": \"box\", \"halfWidth\": 0.4,"
                            + " \"halfHeight\": 0.3}}",
                    i, (i % 20) * 10.0, (i / 20) * 10.0, 0.1 + 0.01 * i, -0.2 + 0.003 * i, 0.5 + 0.01 * i));
        }
        return "{\"format\": \"crappy-scene\", \"version\": 1, \"name\": \"free flight\", \"world\": {\"gravity\": [0, 0],"
                + " \"deltaT\": 0.02, \"iterations\": 1, \"substeps\": 1}, \"bodies\": [\n" + bodies + "]}\n";
    }
}
