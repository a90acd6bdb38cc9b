package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.FilterOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.channels.SeekableByteChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.files.OutputFile;
import spacetow.mcap.McapRecovery;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.RecoveryReport;

/**
 * A disk that fills up during a recording: the recorder stops with an error naming the file, the
 * update and the reason, keeps the partial file, and every chunk written before the failure is
 * recovered and replays without divergence.
 */
class WriteFailureTest {
    private static final long DISK_BYTES = 100_000;
    private static final String DISK_FULL = "No space left on device";

    @TempDir
    Path dir;

    /** A file system with {@code DISK_BYTES} free: bytes up to it reach the file, the write that passes it fails. */
    private static final class FullDisk extends FilterOutputStream {
        private long written;

        FullDisk(OutputStream out) {
            super(out);
        }

        @Override
        public void write(int b) throws IOException {
            write(new byte[] {(byte) b}, 0, 1);
        }

        @Override
        public void write(byte[] b, int off, int len) throws IOException {
            long room = DISK_BYTES - written;
            if (len > room) {
                out.write(b, off, (int) room);
                written = DISK_BYTES;
                throw new IOException(DISK_FULL);
            }
            out.write(b, off, len);
            written += len;
        }
    }

    @Test
    void aFullDiskGivesAClearErrorAndKeepsWhatWasWritten() throws IOException {
        RunInfo run = TraceFiles.pendulum();
        Path out = dir.resolve("pendulum.mcap");
        RecordingOptions options = RecordingOptions.defaults().withFlush(16 * 1024, 2.0);
        TraceWriteException e;
        try (OutputFile file = OutputFile.claim(out, false, List.of())) {
            e = assertThrows(TraceWriteException.class,
                    () -> Recorder.record(run, List.of(), 5000, options, file, FullDisk::new, k -> {
                    }));
        }

        Path partial = e.partial();
        assertTrue(partial.getFileName().toString().matches("pendulum\\.mcap\\.[0-9a-f]{8}\\.partial"), partial.toString());
        assertEquals("writing " + partial + " failed while recording update " + e.update() + ": " + DISK_FULL,
                e.getMessage());
        assertFalse(Files.exists(out), "the trace itself is never half written");
        assertEquals(DISK_BYTES, Files.size(partial), "what reached the disk is kept");

        Path recovered = dir.resolve("recovered.mcap");
        RecoveryReport report;
        try (SeekableByteChannel in = Files.newByteChannel(partial); OutputStream o = Files.newOutputStream(recovered)) {
            report = McapRecovery.recover(in, o, McapWriterOptions.defaults());
        }
        assertFalse(report.nothingRecovered());
        Trace trace = TraceReader.read(recovered);
        assertTrue(trace.updates() > 0 && trace.updates() < e.update(), "recovered up to " + trace.updates());
        assertEquals(trace.updates(), trace.states().size(), "every update up to the last recovered one is there");
        ReplayResult result = new Replayer(trace).replay();
        assertNull(result.divergence());
        assertEquals(trace.states().size(), result.statesCompared());
    }

    @Test
    void aFileThatCannotBeOpenedLeavesNothingBehind() throws IOException {
        RunInfo run = TraceFiles.pendulum();
        Path out = dir.resolve("pendulum.mcap");
        IOException e;
        try (OutputFile file = OutputFile.claim(out, false, List.of())) {
            e = assertThrows(IOException.class, () -> Recorder.record(run, List.of(), 10,
                    RecordingOptions.defaults(), file, stream -> {
                        throw new IOException(DISK_FULL);
                    }, k -> {
                    }));
        }
        assertFalse(e instanceof TraceWriteException, "nothing was written, so there is nothing to recover");
        try (Stream<Path> left = Files.list(dir)) {
            assertEquals(List.of(), left.toList(), "no trace, partial file or lock left");
        }
    }
}
