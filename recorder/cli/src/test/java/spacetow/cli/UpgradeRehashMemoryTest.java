package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.mcap.Metadata;
import spacetow.trace.McapRecordCopy;
import spacetow.trace.TraceFormat;

/**
 * {@code trace upgrade} of a trace whose hashes must be recomputed takes the same memory whatever
 * its number of updates: the re-simulation's hash of every update goes to a scratch file beside
 * the output, not to memory. The trace is one body in free flight for {@value #UPDATES} updates,
 * its state recorded rarely, so the file is small but the updates are many: their hashes (8 bytes
 * each, {@value #UPDATES} × 8 B is over half the heap, and a growing array needs one and a half times that)
 * would not fit in the child's {@value #HEAP_MB} MB heap.
 */
class UpgradeRehashMemoryTest {
    private static final int HEAP_MB = 16;
    private static final int UPDATES = 1_200_000;

    @TempDir
    Path dir;

    @Test
    void recomputingTheHashesOfManyUpdatesFitsInASmallHeap() throws Exception {
        Path scene = Files.writeString(dir.resolve("one.json"), "{\"format\": \"crappy-scene\", \"version\": 1,"
                + " \"name\": \"one body\", \"world\": {\"gravity\": [0, 0], \"deltaT\": 0.02, \"iterations\": 1,"
                + " \"substeps\": 1}, \"bodies\": [{\"name\": \"b\", \"type\": \"dynamic\", \"position\": [0, 0],"
                + " \"velocity\": [0.001, 0], \"angularVelocity\": 0.01, \"shape\": {\"kind\": \"circle\","
                + " \"radius\": 0.5}}]}\n", StandardCharsets.UTF_8);
        Path recorded = dir.resolve("recorded.mcap");
        CliRun.runOk(new String[] {"sim", scene.toString(), "--updates", Integer.toString(UPDATES), "--state-every",
                "100000", "--keyframe-every", "0", "--out", recorded.toString()});
        Path unnamed = dir.resolve("unnamed.mcap");
        McapRecordCopy.copy(recorded, unnamed, r -> r instanceof Metadata m && m.name().equals(TraceFormat.RUN_METADATA)
                ? withoutHashVersion(m) : r);
        Path free = dir.resolve("upgraded-free.mcap");
        CliRun unconstrained = CliRun.run("trace", "upgrade", unnamed.toString(), free.toString());
        assertEquals(ExitCode.OK, unconstrained.code(), unconstrained.err());
        assertTrue(unconstrained.out().contains("recomputed"), unconstrained.out());
        Path small = dir.resolve("upgraded-small.mcap");
        String out = upgradeInSmallHeap(unnamed, small);
        assertEquals(unconstrained.out().replace(free.toString(), "OUT"), out.replace(small.toString(), "OUT"));
        assertEquals(-1, Files.mismatch(free, small), "the upgraded traces are byte for byte the same");
        try (Stream<Path> left = Files.list(dir)) {
            assertEquals(List.of(), left.filter(p -> p.getFileName().toString().endsWith(".hashes")).toList(),
                    "no scratch file is left behind");
        }
    }

    private static Metadata withoutHashVersion(Metadata run) {
        Map<String, String> values = new TreeMap<>(run.metadata());
        values.remove(TraceFormat.HASH_VERSION);
        return new Metadata(run.name(), values);
    }

    /** What {@code trace upgrade} prints in a child JVM of a {@value #HEAP_MB} MB heap; it must exit 0. */
    private String upgradeInSmallHeap(Path in, Path out) throws IOException, InterruptedException {
        List<String> command = List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Xmx" + HEAP_MB + "m", "-cp", System.getProperty("java.class.path"), Main.class.getName(),
                "trace", "upgrade", in.toString(), out.toString());
        Path err = dir.resolve("upgrade.err");
        Process p = new ProcessBuilder(command).redirectError(err.toFile()).start();
        String printed = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), "trace upgrade did not finish within 120 s");
        assertEquals(ExitCode.OK, p.exitValue(), Files.readString(err));
        return printed;
    }
}
