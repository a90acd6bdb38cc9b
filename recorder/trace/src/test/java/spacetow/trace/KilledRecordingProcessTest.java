package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.nio.channels.SeekableByteChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.mcap.McapRecovery;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.RecoveryReport;

/**
 * A format-2 recording process killed with SIGKILL at about 0.5 s, 2 s and 8 s after its file
 * appeared: {@code mcap recover} gets back the header, metadata, schemas, channels and the scene
 * file in every case, and every update whose messages were handed to the writer more than one
 * second before the kill. The margin of 0.25 s on top of that second covers what the promise
 * cannot: the time the writer thread needs to compress and write a chunk once it is due. Killed
 * right after its first update, it still leaves all of the file's opening, which the writer
 * thread writes and flushes while the simulation is built and the first update waits for.
 */
class KilledRecordingProcessTest {
    private static final long SECOND = 1_000_000_000L;
    private static final long MARGIN = SECOND / 4;

    @TempDir
    Path dir;

    @ParameterizedTest(name = "killed at {0} ms")
    @ValueSource(longs = {500, 2000, 8000})
    void everythingOlderThanASecondIsRecovered(long killAfterMillis) throws IOException, InterruptedException {
        Path partial = dir.resolve("paced.mcap.partial");
        Process child = pacedRecording(partial);
        List<long[]> done = new ArrayList<>();
        long killedAt;
        try (BufferedReader lines = new BufferedReader(new InputStreamReader(child.getInputStream(), StandardCharsets.UTF_8))) {
            String first = lines.readLine();
            assertTrue(first != null && first.startsWith("done 0 "), "the recording did not start: " + first);
            long started = System.nanoTime();
            long killAt = started + killAfterMillis * 1_000_000L;
            while (System.nanoTime() < killAt) {
                String line = lines.readLine();
                if (line == null) {
                    break;
                }
                String[] parts = line.split(" ");
                done.add(new long[] {Long.parseLong(parts[1]), Long.parseLong(parts[2])});
            }
            killedAt = System.nanoTime();
            child.destroyForcibly();
            assertTrue(child.waitFor(30, TimeUnit.SECONDS), "the killed recorder did not end");
        }
        long due = 0;
        for (long[] d : done) {
            if (d[1] <= killedAt - SECOND - MARGIN) {
                due = d[0];
            }
        }
        Path recovered = dir.resolve("recovered.mcap");
        RecoveryReport report = recoverOpening(partial, recovered);
        if (due == 0) {
            return;
        }
        Trace trace = TraceReader.read(recovered);
        assertTrue(trace.updates() >= due, "updates handed over a second before the kill: " + due
                + ", recovered: " + trace.updates() + "; " + report);
        assertEquals(trace.updates(), trace.states().size(), "every update up to the last recovered one is there");
        assertNull(new Replayer(trace).replay().divergence());
    }

    @Test
    void killedRightAfterItsFirstUpdateLeavesTheWholeOpening() throws IOException, InterruptedException {
        Path partial = dir.resolve("first.mcap.partial");
        Process child = pacedRecording(partial);
        try (BufferedReader lines = new BufferedReader(new InputStreamReader(child.getInputStream(), StandardCharsets.UTF_8))) {
            String line = lines.readLine();
            while (line != null && !line.startsWith("done 1 ")) {
                line = lines.readLine();
            }
            child.destroyForcibly();
            assertTrue(line != null, "the recording ended before its first update");
            assertTrue(child.waitFor(30, TimeUnit.SECONDS), "the killed recorder did not end");
        }
        RecoveryReport report = recoverOpening(partial, dir.resolve("recovered.mcap"));
        assertTrue(report.count("Schema") >= 5, report.toString());
        assertTrue(report.headerFound(), report.toString());
    }

    private static Process pacedRecording(Path partial) throws IOException {
        return new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", System.getProperty("java.class.path"), "-Dspacetow.repo.root=" + TraceFiles.root(),
                PacedRecording.class.getName(), partial.toString()).redirectErrorStream(true).start();
    }

    /** Recovers {@code partial} into {@code recovered}, asserting that the file's opening is all there. */
    private static RecoveryReport recoverOpening(Path partial, Path recovered) throws IOException {
        RecoveryReport report;
        try (SeekableByteChannel in = Files.newByteChannel(partial); OutputStream out = Files.newOutputStream(recovered)) {
            report = McapRecovery.recover(in, out, McapWriterOptions.defaults());
        }
        Map<String, Long> records = report.recovered();
        assertEquals(2L, records.get("Metadata"), report.toString());
        assertEquals(1L, records.get("Attachment"), "the scene file is written before the first update: " + report);
        assertTrue(records.getOrDefault("Channel", 0L) >= 5, report.toString());
        return report;
    }
}
