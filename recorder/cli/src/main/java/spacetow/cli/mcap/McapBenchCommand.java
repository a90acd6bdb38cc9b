package spacetow.cli.mcap;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import spacetow.cli.ExitCode;
import spacetow.cli.UserInputException;
import spacetow.mcap.Channel;
import spacetow.mcap.Compression;
import spacetow.mcap.Header;
import spacetow.mcap.McapIndexedReader;
import spacetow.mcap.McapRecord;
import spacetow.mcap.McapStreamReader;
import spacetow.mcap.McapWriter;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.Message;
import spacetow.mcap.MessageCursor;
import spacetow.mcap.MessageQuery;
import spacetow.mcap.Schema;

/**
 * {@code spacetow mcap bench}: write and read throughput of the MCAP library for each compression.
 * Messages are trace-like JSON body states from a seeded generator, so runs are comparable.
 * Throughput counts message payload bytes per second of wall time; the best of several runs is
 * reported, after one warm-up run. Writing goes to memory; the streamed read is from memory, the
 * indexed read from a temporary file (normally in the page cache).
 */
@Command(name = "bench", mixinStandardHelpOptions = true, description = "Measure MCAP write and read throughput (MB/s of message payload) for none, "
        + "lz4 and zstd.")
final class McapBenchCommand implements Callable<Integer> {
    @Option(names = "--megabytes", paramLabel = "MB", description = "Message payload per run, in MB (default 64).")
    int megabytes = 64;

    @Option(names = "--runs", paramLabel = "N", description = "Timed runs per figure; the best is shown (default 3).")
    int runs = 3;

    @Option(names = "--chunk-size", paramLabel = "BYTES", description = "Chunk size (default 1 MiB).")
    long chunkSize = McapWriterOptions.DEFAULT_CHUNK_SIZE;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        if (megabytes < 1 || megabytes > 1024) {
            throw new UserInputException("--megabytes must be in 1..1024 but was " + megabytes);
        }
        if (runs < 1) {
            throw new UserInputException("--runs must be >= 1 but was " + runs);
        }
        if (chunkSize < 1024) {
            throw new UserInputException("--chunk-size must be >= 1024 but was " + chunkSize);
        }
        List<Message> messages = messages((long) megabytes * 1_000_000L);
        long payload = messages.stream().mapToLong(m -> m.data().length).sum();
        PrintWriter out = spec.commandLine().getOut();
        out.println(String.format(Locale.ROOT, "%d messages, %.1f MB payload, chunk size %d, best of %d runs",
                messages.size(), payload / 1e6, chunkSize, runs));
        out.println(String.format(Locale.ROOT, "%-6s %12s %12s %12s %14s %8s", "codec", "write MB/s", "stream MB/s",
                "indexed MB/s", "file bytes", "ratio"));
        for (Compression compression : Compression.values()) {
            McapWriterOptions options = McapWriterOptions.builder().compression(compression).chunkSize(chunkSize).build();
            byte[] file = write(messages, options);
            double write = best(() -> write(messages, options), payload);
            double stream = best(() -> streamRead(file, messages.size()), payload);
            Path temp = Files.createTempFile("spacetow-bench", ".mcap");
            try {
                Files.write(temp, file);
                double indexed = best(() -> indexedRead(temp, messages.size()), payload);
                out.println(String.format(Locale.ROOT, "%-6s %12.1f %12.1f %12.1f %14d %8.2f",
                        compression == Compression.NONE ? "none" : compression.wireName(), write, stream, indexed,
                        file.length, (double) payload / file.length));
            } finally {
                Files.deleteIfExists(temp);
            }
            out.flush();
        }
        return ExitCode.OK;
    }

    private interface Run {
        void run() throws IOException;
    }

    /** Best throughput in MB/s over the runs, after one warm-up. */
    private double best(Run run, long bytes) throws IOException {
        run.run();
        long bestNanos = Long.MAX_VALUE;
        for (int i = 0; i < runs; i++) {
            long start = System.nanoTime();
            run.run();
            bestNanos = Math.min(bestNanos, System.nanoTime() - start);
        }
        return bytes / 1e6 / (bestNanos / 1e9);
    }

    private static byte[] write(List<Message> messages, McapWriterOptions options) throws IOException {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (McapWriter writer = new McapWriter(bytes, options)) {
            writer.writeHeader(new Header("", "spacetow bench"));
            writer.writeSchema(new Schema(1, "BodyStates", "jsonschema", "{\"type\":\"object\"}".getBytes(StandardCharsets.UTF_8)));
            writer.writeChannel(new Channel(1, 1, "/state", "json", Map.of()));
            for (Message message : messages) {
                writer.writeMessage(message);
            }
        }
        return bytes.toByteArray();
    }

    private static void streamRead(byte[] file, int expected) throws IOException {
        McapStreamReader reader = new McapStreamReader(new ByteArrayInputStream(file));
        int count = 0;
        for (McapRecord record = reader.next(); record != null; record = reader.next()) {
            count += record instanceof Message ? 1 : 0;
        }
        check(count, expected);
    }

    private static void indexedRead(Path file, int expected) throws IOException {
        int count = 0;
        try (McapIndexedReader reader = McapIndexedReader.open(file)) {
            MessageCursor cursor = reader.messages(MessageQuery.all());
            while (cursor.next() != null) {
                count++;
            }
        }
        check(count, expected);
    }

    private static void check(int count, int expected) {
        if (count != expected) {
            throw new IllegalStateException("benchmark read " + count + " messages, wrote " + expected);
        }
    }

    /** Seeded JSON body states, one message per simulated step of 20 ms, until {@code bytes} of payload. */
    static List<Message> messages(long bytes) {
        SplittableRandom random = new SplittableRandom(1234);
        List<Message> out = new ArrayList<>();
        long total = 0;
        for (int step = 0; total < bytes; step++) {
            StringBuilder json = new StringBuilder("{\"step\":").append(step).append(",\"bodies\":[");
            for (int body = 0; body < 6; body++) {
                json.append(body == 0 ? "" : ",").append("{\"id\":").append(body)
                        .append(",\"x\":").append(random.nextInt(1_000_000) / 1000.0)
                        .append(",\"y\":").append(random.nextInt(1_000_000) / 1000.0)
                        .append(",\"angle\":").append(random.nextInt(6283) / 1000.0)
                        .append(",\"vx\":").append(random.nextInt(20_000) / 1000.0)
                        .append(",\"vy\":").append(random.nextInt(20_000) / 1000.0).append('}');
            }
            byte[] data = json.append("]}").toString().getBytes(StandardCharsets.UTF_8);
            long time = step * 20_000_000L;
            out.add(new Message(1, step & 0xFFFF_FFFFL, time, time, data));
            total += data.length;
        }
        return out;
    }
}
