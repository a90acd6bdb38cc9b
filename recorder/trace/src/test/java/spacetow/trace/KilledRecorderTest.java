package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.channels.SeekableByteChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import spacetow.game.GameEvent;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.InputFrame;
import spacetow.mcap.McapRecovery;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.RecoveryReport;

/**
 * A format-1 recorder killed mid-run: the file then holds exactly the bytes handed to the
 * operating system so far. With its flush cadence in simulated time, every chunk but the last one
 * open survives, so the recovered trace reaches to within one flush interval of the kill, and
 * replays without divergence. (Format 2 flushes by wall time: KilledRecordingProcessTest kills a
 * real recording process.)
 */
class KilledRecorderTest {
    private static final int KILLED_AT = 1777;

    @TempDir
    Path dir;

    /** What reaches the file: everything written until the kill, nothing after. */
    private static final class DyingStream extends OutputStream {
        final ByteArrayOutputStream file = new ByteArrayOutputStream();
        boolean dead;

        @Override
        public void write(int b) {
            if (!dead) {
                file.write(b);
            }
        }

        @Override
        public void write(byte[] b, int off, int len) {
            if (!dead) {
                file.write(b, off, len);
            }
        }
    }

    /** The pendulum, which kills the recorder's output as update {@code KILLED_AT} is about to be recorded. */
    private static final class Killing extends ForwardingSimulation {
        final DyingStream stream;
        long updates;

        Killing(Simulation inner, DyingStream stream) {
            super(inner);
            this.stream = stream;
        }

        @Override
        public List<GameEvent> step(InputFrame frame) {
            if (++updates == KILLED_AT) {
                stream.dead = true;
                throw new IllegalStateException("killed");
            }
            return inner.step(frame);
        }
    }

    @Test
    void killedRecorderLosesAtMostTheLastChunk() throws IOException {
        RunInfo run = TraceFiles.pendulum();
        DyingStream stream = new DyingStream();
        RecordingOptions options = RecordingOptions.defaults().withFlush(64 * 1024, 1.0)
                .withFormatVersion(TraceFormat.VERSION_1);
        try {
            Recorder.record(new Killing(Simulations.build(run), stream), run, List.of(), 3000, options, stream);
        } catch (IllegalStateException expected) {
            assertEquals("killed", expected.getMessage());
        }
        Path partial = Files.write(dir.resolve("killed.mcap.partial"), stream.file.toByteArray());
        Path recovered = dir.resolve("recovered.mcap");
        RecoveryReport report;
        try (SeekableByteChannel in = Files.newByteChannel(partial); OutputStream out = Files.newOutputStream(recovered)) {
            report = McapRecovery.recover(in, out, McapWriterOptions.defaults());
        }
        Trace trace = TraceReader.read(recovered);
        long last = trace.states().lastKey();
        long perFlush = Math.round(JsonTraceWriter.FLUSH_SIMULATED_SECONDS / run.config().deltaT());
        assertTrue(last < KILLED_AT && last >= KILLED_AT - 1 - perFlush,
                "recovered up to update " + last + " of " + (KILLED_AT - 1) + "; " + report);
        assertEquals(last, trace.states().size(), "every update up to the last recovered one is there");
        assertNull(new Replayer(trace).replay().divergence());
    }
}
