package spacetow.mcap;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.Arrays;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * Damaged input must give either a result or {@link McapFormatException}: never another
 * exception, a hang or an out-of-memory. Every reader of the package is run on every damaged file:
 * streamed, indexed, doctor and recovery. The timeouts only catch hangs; they are far above the
 * normal running time of a second or two.
 */
class McapRobustnessTest {
    /** Counts of how each damaged file came out, to show the test exercised both outcomes. */
    private int rejected;
    private int accepted;
    private int recovered;

    @Test
    @Timeout(value = 120, unit = TimeUnit.SECONDS)
    void smallFileTruncatedAtEveryOffset() throws IOException {
        for (Compression compression : Compression.values()) {
            byte[] file = SampleFiles.write(McapWriterOptions.builder().compression(compression).chunkSize(256).build(), 12);
            for (int length = 0; length < file.length; length++) {
                byte[] cut = Arrays.copyOf(file, length);
                exerciseAll(cut, "truncated " + compression + " file at " + length + " of " + file.length);
            }
            exerciseAll(file, "whole file");
        }
        assertTrue(rejected > 1000, "truncated files must be rejected, rejected " + rejected);
    }

    @Test
    @Timeout(value = 300, unit = TimeUnit.SECONDS)
    void tenThousandSeededMutationsOfALargerFile() throws IOException {
        byte[] file = SampleFiles.write(McapWriterOptions.builder().compression(Compression.ZSTD).chunkSize(1024).build(), 150);
        assertTrue(file.length > 3000, "file of " + file.length + " bytes");
        mutate(file, 10_000, 20261213L);
        assertTrue(rejected > 1000 && accepted > 10, "rejected " + rejected + ", accepted " + accepted);
    }

    @Test
    @Timeout(value = 300, unit = TimeUnit.SECONDS)
    void seededMutationsOfLz4AndUncompressedFiles() throws IOException {
        for (Compression compression : new Compression[] {Compression.LZ4, Compression.NONE}) {
            for (boolean chunked : new boolean[] {true, false}) {
                byte[] file = SampleFiles.write(McapWriterOptions.builder().compression(compression).chunked(chunked)
                        .chunkSize(1024).build(), 100);
                mutate(file, 500, compression.ordinal() * 2L + (chunked ? 1 : 0));
            }
        }
    }

    /** Mutations: 1 to 4 random bytes replaced, flipped bits, or a run of bytes overwritten. */
    private void mutate(byte[] file, int count, long seed) throws IOException {
        SplittableRandom random = new SplittableRandom(seed);
        for (int i = 0; i < count; i++) {
            byte[] damaged = file.clone();
            int kind = random.nextInt(3);
            int edits = 1 + random.nextInt(4);
            for (int e = 0; e < edits; e++) {
                int at = random.nextInt(damaged.length);
                if (kind == 0) {
                    damaged[at] = (byte) random.nextInt(256);
                } else if (kind == 1) {
                    damaged[at] ^= (byte) (1 << random.nextInt(8));
                } else {
                    int run = 1 + random.nextInt(16);
                    for (int j = at; j < Math.min(damaged.length, at + run); j++) {
                        damaged[j] = (byte) (random.nextBoolean() ? 0xFF : random.nextInt(256));
                    }
                }
            }
            exerciseAll(damaged, "mutation " + i + " (seed " + seed + ")");
        }
    }

    private void exerciseAll(byte[] data, String what) {
        run(what + ", streamed reader", () -> {
            McapStreamReader reader = new McapStreamReader(new ByteArrayInputStream(data));
            while (reader.next() != null) {
                // drain every record
            }
        });
        run(what + ", indexed reader", () -> {
            try (McapIndexedReader reader = McapIndexedReader.open(new InMemoryChannel(data))) {
                reader.readMessages(MessageQuery.all());
                for (AttachmentIndex index : reader.summary().attachmentIndexes()) {
                    reader.readAttachment(index);
                }
            }
        });
        run(what + ", doctor", () -> McapDoctor.check(new InMemoryChannel(data)));
        run(what + ", recovery", () -> {
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            RecoveryReport report = McapRecovery.recover(new InMemoryChannel(data), out,
                    McapWriterOptions.builder().compression(Compression.NONE).build());
            if (!report.nothingRecovered() && ++recovered % 10 == 0) {
                // What recovery writes must itself be a valid file (checked on every tenth, to keep the test fast).
                assertEquals(java.util.List.of(), McapDoctor.check(new InMemoryChannel(out.toByteArray())).problems(), what);
            }
        });
    }

    private interface Action {
        void run() throws IOException;
    }

    private void run(String what, Action action) {
        try {
            action.run();
            accepted++;
        } catch (McapFormatException expected) {
            rejected++;
        } catch (IOException | RuntimeException | Error e) {
            if (e instanceof org.opentest4j.AssertionFailedError) {
                throw (org.opentest4j.AssertionFailedError) e;
            }
            fail(what + ": " + e, e);
        }
    }
}
