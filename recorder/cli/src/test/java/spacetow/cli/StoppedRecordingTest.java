package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.io.TempDir;
import spacetow.trace.Replayer;
import spacetow.trace.Trace;
import spacetow.trace.TraceReader;

/**
 * SIGINT and SIGTERM during {@code spacetow record} (a child JVM, interpreted so it is still
 * recording when the signal comes): the trace is finished as a complete file of the updates done,
 * one line says how many were kept, and the exit code is 130 or 143.
 */
class StoppedRecordingTest {
    private static final Pattern PROGRESS = Pattern.compile("recording .*: \\d+/6390 updates .*");
    private static final Pattern KEPT = Pattern.compile("stopped by (SIG\\w+): kept (\\d+) of 6390 updates in .*");

    @TempDir
    Path dir;

    @ParameterizedTest(name = "SIG{0}")
    @ValueSource(strings = {"INT", "TERM"})
    void aSignalFinishesAValidTraceOfTheUpdatesDone(String signal) throws IOException, InterruptedException {
        Path out = dir.resolve("stopped.mcap");
        String root = System.getProperty("spacetow.repo.root", "..");
        Path log = dir.resolve("out.txt");
        Path err = dir.resolve("err.txt");
        Process child = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-Xint",
                "-cp", System.getProperty("java.class.path"), Main.class.getName(), "record", "--level", "3",
                "--input", Path.of(root, "fixtures/inputs/level3-complete.txt").toString(), "--out", out.toString())
                .redirectOutput(log.toFile()).redirectError(err.toFile()).start();
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
        while (!OutputSafetyTest.writing(out) && child.isAlive() && System.nanoTime() < deadline) {
            Thread.sleep(20);
        }
        Thread.sleep(1500);
        Process kill = new ProcessBuilder("kill", "-" + signal, Long.toString(child.pid())).start();
        assertEquals(0, kill.waitFor());
        assertTrue(child.waitFor(60, TimeUnit.SECONDS), "the recorder did not finish after SIG" + signal);
        List<String> lines = Files.readAllLines(log, StandardCharsets.UTF_8);
        assertEquals(signal.equals("INT") ? 130 : 143, child.exitValue(), String.join("\n", lines));
        assertEquals(1, lines.size(), "one line: " + lines);
        // A slow start (a loaded machine, -Xint) may let the plain progress line of a run off a
        // terminal reach standard error first; nothing else may be there.
        for (String line : Files.readAllLines(err, StandardCharsets.UTF_8)) {
            assertTrue(PROGRESS.matcher(line).matches(), "standard error: " + line);
        }
        Matcher m = KEPT.matcher(lines.get(0));
        assertTrue(m.matches(), lines.get(0));
        assertEquals("SIG" + signal, m.group(1));
        Trace trace = TraceReader.read(out);
        assertEquals(Long.parseLong(m.group(2)), trace.updates());
        assertEquals(trace.updates(), trace.states().size(), "a state for every update kept");
        assertTrue(trace.updates() > 0 && trace.updates() < 6390, "kept " + trace.updates());
        assertNull(new Replayer(trace).replay().divergence());
    }
}
