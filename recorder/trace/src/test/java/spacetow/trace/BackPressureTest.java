package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.OutputStream;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.mcap.Channel;
import spacetow.mcap.Compression;
import spacetow.mcap.Header;
import spacetow.mcap.McapWriter;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.Message;
import spacetow.mcap.Schema;

/**
 * A writer thread slower than the messages handed to it (a disk that takes 2 ms per write) makes
 * the producer wait instead of piling the messages up: the backlog never passes the ring's
 * capacity, the producer allocates nothing per message however long it waits, and every message
 * reaches the file intact and in order, including ones too large for the ring (handed over in
 * pieces, which allocate nothing either) and ones that wrap around its end.
 */
class BackPressureTest {
    private static final com.sun.management.ThreadMXBean THREADS =
            (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
    private static final int RING = 4096;
    private static final int MESSAGES = 600;

    @TempDir
    Path dir;

    /** Takes 2 ms per write, as a slow or busy disk would. */
    private static final class SlowStream extends OutputStream {
        private final OutputStream inner;

        SlowStream(OutputStream inner) {
            this.inner = inner;
        }

        @Override
        public void write(int b) throws IOException {
            inner.write(b);
        }

        @Override
        public void write(byte[] b, int off, int len) throws IOException {
            try {
                Thread.sleep(2);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            inner.write(b, off, len);
        }

        @Override
        public void close() throws IOException {
            inner.close();
        }
    }

    @Test
    void aSlowWriterHoldsTheProducerBackWithoutGrowingMemory() throws IOException {
        Path file = dir.resolve("slow.mcap");
        byte[] payload = new byte[2 * RING];
        long allocated;
        long highWater;
        try (OutputStream stream = new SlowStream(Files.newOutputStream(file))) {
            McapWriter mcap = new McapWriter(stream, McapWriterOptions.builder().compression(Compression.NONE, 0)
                    .chunkSize(1024).build());
            mcap.writeHeader(new Header("test", "test"));
            mcap.writeSchema(new Schema(1, "bytes", "raw", new byte[0]));
            mcap.writeChannel(new Channel(1, 1, "/bytes", "raw", Map.of()));
            BackgroundMcapWriter writer = new BackgroundMcapWriter(1_000_000_000L, () -> mcap, RING);
            long before = THREADS.getCurrentThreadAllocatedBytes();
            for (int i = 0; i < MESSAGES; i++) {
                int length = length(i);
                Arrays.fill(payload, 0, length, (byte) i);
                writer.write(1, i + 1, i, payload, length);
            }
            allocated = THREADS.getCurrentThreadAllocatedBytes() - before;
            writer.finish();
            highWater = writer.highWater();
            writer.close();
        }
        assertTrue(highWater <= RING, "backlog reached " + highWater + " bytes, more than the ring's " + RING);
        long total = 0;
        for (int i = 0; i < MESSAGES; i++) {
            total += length(i);
        }
        assertTrue(total > 50L * RING, "the messages are many times the ring");
        assertTrue(allocated <= 4096, "the producer allocated " + allocated + " bytes for " + MESSAGES
                + " messages, large ones included; it should allocate nothing per message");
        List<Message> messages = TraceFiles.messages(file);
        assertEquals(MESSAGES, messages.size());
        for (int i = 0; i < MESSAGES; i++) {
            byte[] expected = new byte[length(i)];
            Arrays.fill(expected, (byte) i);
            assertEquals(i + 1, messages.get(i).sequence());
            assertEquals(i, messages.get(i).logTime());
            assertArrayEquals(expected, messages.get(i).data(), "message " + i);
        }
    }

    /** Mostly small payloads of varying length (so entries wrap at every offset), every 50th one larger than a quarter of the ring. */
    private static int length(int i) {
        return i % 50 == 49 ? RING + 3 * i : 100 + (i * 37) % 700;
    }
}
