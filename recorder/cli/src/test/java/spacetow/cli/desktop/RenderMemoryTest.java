package spacetow.cli.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import spacetow.cli.CliRun;
import spacetow.cli.ExitCode;
import spacetow.cli.Main;
import spacetow.desktop.BurstTraces;

/**
 * {@code render} reads a trace a window at a time, and a window ends where the bytes it decoded
 * pass its budget: on a trace whose bytes lie in one stretch of updates ({@link BurstTraces}, 64
 * MiB in 64 updates, little elsewhere), indexed and unindexed, a child JVM whose heap is below the
 * stretch's size draws an update inside the stretch (resuming at the keyframe before it) and one
 * past it, byte for byte the picture an unconstrained run draws.
 */
class RenderMemoryTest {
    /** The child's heap: below the stretch's 64 MiB, which one window of the trace's average span holds. */
    private static final int HEAP_MB = 32;

    @TempDir
    Path dir;

    @ParameterizedTest(name = "indexed {0}")
    @ValueSource(booleans = {true, false})
    void rendersInAndAfterABurstInASmallHeap(boolean indexed) throws Exception {
        Path trace = BurstTraces.write(dir, indexed);
        assertTrue(BurstTraces.decompressedBytes(trace) > 2L * HEAP_MB << 20, "the stretch is twice the heap");
        for (long update : new long[] {(BurstTraces.BURST_FIRST + BurstTraces.BURST_LAST) / 2,
                BurstTraces.BURST_LAST + 20}) {
            Path free = dir.resolve("free-" + update + ".png");
            Path small = dir.resolve("small-" + update + ".png");
            String[] args = {"render", trace.toString(), "--update", Long.toString(update), "--width", "320",
                "--height", "180", "--out", ""};
            args[args.length - 1] = free.toString();
            CliRun unconstrained = CliRun.run(args);
            assertEquals(ExitCode.OK, unconstrained.code(), unconstrained.err());
            args[args.length - 1] = small.toString();
            runInSmallHeap(args);
            assertEquals(-1, Files.mismatch(free, small), "update " + update + " drawn the same in a small heap");
        }
    }

    /** Runs the command in a child JVM of a {@value #HEAP_MB} MB heap; it must exit 0. */
    private void runInSmallHeap(String... args) throws Exception {
        List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Xmx" + HEAP_MB + "m", "-Djava.awt.headless=true", "-cp", System.getProperty("java.class.path"),
                Main.class.getName()));
        command.addAll(List.of(args));
        Path log = dir.resolve("render.log");
        Process process = new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(log.toFile()).start();
        assertTrue(process.waitFor(120, TimeUnit.SECONDS), "render did not finish within 120 s");
        assertEquals(ExitCode.OK, process.exitValue(), Files.readString(log, StandardCharsets.UTF_8));
    }
}
