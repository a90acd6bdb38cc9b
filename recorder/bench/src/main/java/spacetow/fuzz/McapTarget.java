package spacetow.fuzz;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Map;
import spacetow.mcap.Attachment;
import spacetow.mcap.AttachmentIndex;
import spacetow.mcap.Channel;
import spacetow.mcap.Compression;
import spacetow.mcap.Header;
import spacetow.mcap.InMemoryChannel;
import spacetow.mcap.McapDoctor;
import spacetow.mcap.McapFormatException;
import spacetow.mcap.McapIndexedReader;
import spacetow.mcap.McapRecovery;
import spacetow.mcap.McapStreamReader;
import spacetow.mcap.McapWriter;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.Message;
import spacetow.mcap.MessageQuery;
import spacetow.mcap.Metadata;
import spacetow.mcap.MetadataIndex;
import spacetow.mcap.Schema;

/**
 * The MCAP readers: each case is read by the streamed reader (every record), the indexed reader
 * (every message, attachment and metadata record through the summary), the doctor and the
 * recovery. Documented rejection: {@link McapFormatException}.
 */
final class McapTarget implements FuzzTarget {
    private static final int MESSAGES = 40;

    @Override
    public String name() {
        return "mcap";
    }

    /**
     * Small files of every layout: zstd, lz4 and uncompressed chunks, and unchunked; with CRCs, and
     * without them, so that mutations also reach the record parsers behind the CRC checks.
     */
    @Override
    public List<byte[]> corpus() {
        return List.of(sample(McapWriterOptions.builder().compression(Compression.ZSTD).chunkSize(512).build()),
                sample(McapWriterOptions.builder().compression(Compression.LZ4).chunkSize(512).build()),
                sample(McapWriterOptions.builder().compression(Compression.NONE).chunkSize(512).build()),
                sample(McapWriterOptions.builder().chunked(false).build()),
                sample(McapWriterOptions.builder().compression(Compression.NONE).chunkSize(512).crcs(false).build()),
                sample(McapWriterOptions.builder().chunked(false).crcs(false).build()));
    }

    @Override
    public boolean text() {
        return false;
    }

    @Override
    public void exercise(byte[] data) throws IOException {
        McapStreamReader stream = new McapStreamReader(new ByteArrayInputStream(data));
        while (stream.next() != null) {
            // every record, chunks expanded and CRCs checked
        }
        try (McapIndexedReader reader = McapIndexedReader.open(new InMemoryChannel(data))) {
            reader.readMessages(MessageQuery.all());
            for (AttachmentIndex index : reader.summary().attachmentIndexes()) {
                reader.readAttachment(index);
            }
            for (MetadataIndex index : reader.summary().metadataIndexes()) {
                reader.readMetadata(index);
            }
        } catch (McapFormatException e) {
            // The indexed reader rejected it; the doctor and the recovery must still cope.
        }
        McapDoctor.check(new InMemoryChannel(data));
        McapRecovery.recover(new InMemoryChannel(data), new ByteArrayOutputStream(),
                McapWriterOptions.builder().compression(Compression.NONE).build());
    }

    @Override
    public boolean documented(Throwable failure) {
        return failure instanceof McapFormatException;
    }

    private static byte[] sample(McapWriterOptions options) {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (McapWriter writer = new McapWriter(bytes, options)) {
            writer.writeHeader(new Header("fuzz", "spacetow-fuzz"));
            writer.writeSchema(new Schema(1, "Pose", "jsonschema", "{\"type\":\"object\"}".getBytes(StandardCharsets.UTF_8)));
            writer.writeChannel(new Channel(1, 1, "/pose", "json", Map.of("rate", "50")));
            writer.writeChannel(new Channel(2, 0, "/raw", "bytes", Map.of()));
            for (int i = 0; i < MESSAGES; i++) {
                long time = 1_000_000L * i;
                byte[] payload = i % 2 == 0 ? ("{\"x\":" + i + "}").getBytes(StandardCharsets.UTF_8) : new byte[] {(byte) i, 7};
                writer.writeMessage(new Message(1 + i % 2, i / 2, time, time, payload));
            }
            writer.writeAttachment(new Attachment(5, 6, "notes.txt", "text/plain", "hello".getBytes(StandardCharsets.UTF_8)));
            writer.writeMetadata(new Metadata("run", Map.of("seed", "1")));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return bytes.toByteArray();
    }
}
