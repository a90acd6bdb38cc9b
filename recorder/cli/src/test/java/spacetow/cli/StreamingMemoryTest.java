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
import spacetow.mcap.ChunkIndex;
import spacetow.mcap.McapIndexedReader;

/**
 * {@code verify} and {@code diff} walk a trace one chunk at a time: in a child JVM whose heap is
 * well below the trace's decompressed size (a whole read would need several times that size) they
 * succeed and print what an unconstrained run prints. The trace is a scene of bodies in free
 * flight, every value changing every update, written uncompressed in the test's directory.
 */
class StreamingMemoryTest {
    /** The child's heap. */
    private static final int HEAP_MB = 16;
    private static final int BODIES = 150;
    private static final int UPDATES = 4000;

    @TempDir
    static Path dir;

    private static Path trace;

    @BeforeAll
    static void recordTrace() throws IOException {
        Path scene = Files.writeString(dir.resolve("flight.json"), scene(), StandardCharsets.UTF_8);
        trace = dir.resolve("flight.mcap");
        CliRun.runOk(new String[] {"sim", scene.toString(), "--updates", Integer.toString(UPDATES), "--compression",
                "none", "--out", trace.toString()});
    }

    @Test
    void theTraceIsSeveralTimesTheChildsHeap() throws IOException {
        long decompressed = 0;
        try (McapIndexedReader reader = McapIndexedReader.open(trace)) {
            for (ChunkIndex chunk : reader.summary().chunkIndexes()) {
                decompressed += chunk.uncompressedSize();
            }
        }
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

    private static void assertSameAsUnconstrained(String... args) throws Exception {
        CliRun unconstrained = CliRun.run(args);
        assertEquals(ExitCode.OK, unconstrained.code(), unconstrained.err());
        List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Xmx" + HEAP_MB + "m", "-cp", System.getProperty("java.class.path"), Main.class.getName()));
        command.addAll(List.of(args));
        Path err = dir.resolve(args[0] + ".err");
        Process p = new ProcessBuilder(command).redirectError(err.toFile()).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), String.join(" ", args) + " did not finish within 120 s");
        assertEquals(ExitCode.OK, p.exitValue(), Files.readString(err));
        assertEquals(unconstrained.out(), out);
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
