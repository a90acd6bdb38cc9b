package spacetow.mcap;

import com.github.luben.zstd.ZstdOutputStream;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.util.List;
import java.util.Map;
import net.jpountz.lz4.LZ4FrameOutputStream;

/**
 * Hostile MCAP files, built on the fly (never committed: a bomb is kilobytes on disk but gigabytes
 * once expanded): decompression bombs and conflicting redefinitions, on their own or grafted onto
 * a real file so that a trace reader meets them too. Grafted files lose their summary, so every
 * reader has to scan the data section and so meets the graft whatever it reads.
 */
public final class HostileFiles {
    private HostileFiles() {
    }

    /**
     * A Chunk of {@code compression} that really expands to {@code realSize} zero bytes but states
     * {@code statedSize} as its uncompressed size.
     */
    public static Chunk bombChunk(Compression compression, long statedSize, long realSize) throws IOException {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (OutputStream out = compression == Compression.ZSTD ? new ZstdOutputStream(bytes, 1)
                : new LZ4FrameOutputStream(bytes, LZ4FrameOutputStream.BLOCKSIZE.SIZE_4MB)) {
            byte[] zeros = new byte[1 << 20];
            for (long left = realSize; left > 0; left -= zeros.length) {
                out.write(zeros, 0, (int) Math.min(zeros.length, left));
            }
        }
        return new Chunk(0, 0, statedSize, 0, compression.wireName(), bytes.toByteArray());
    }

    /** A whole file (Header, the chunk, DataEnd, Footer) around {@link #bombChunk}. */
    public static byte[] bombFile(Compression compression, long statedSize, long realSize) throws IOException {
        return file(List.of(bombChunk(compression, statedSize, realSize)));
    }

    /** A file whose channel 1 is defined as {@code /a} and then again as {@code /b}, a message after each. */
    public static byte[] conflictingChannelFile() {
        return file(List.of(new Channel(1, 0, "/a", "json", Map.of()), message(1, 1), new Channel(1, 0, "/b", "json", Map.of()),
                message(1, 2)));
    }

    /** {@code original}'s data section with {@code extra} appended to it, then DataEnd and Footer without a summary. */
    public static byte[] graft(byte[] original, List<McapRecord> extra) throws IOException {
        ByteSink sink = new ByteSink(original.length + 1024);
        McapStreamReader reader = new McapStreamReader(new ByteArrayInputStream(original), new ReadOptions(false, false));
        long dataEnd = -1;
        for (McapRecord r = reader.next(); r != null && dataEnd < 0; r = reader.next()) {
            if (r instanceof DataEnd) {
                dataEnd = reader.recordOffset();
            }
        }
        if (dataEnd < 0) {
            throw new IllegalArgumentException("the original file has no DataEnd");
        }
        sink.bytes(original, 0, (int) dataEnd);
        for (McapRecord record : extra) {
            RecordCodec.write(sink, record, false, false);
        }
        end(sink);
        return sink.toByteArray();
    }

    /** The first channel of {@code original}'s summary under its id with another topic. */
    public static Channel conflictingChannelFor(byte[] original) throws IOException {
        try (McapIndexedReader reader = McapIndexedReader.open(new InMemoryChannel(original))) {
            Channel first = reader.summary().channels().values().iterator().next();
            return new Channel(first.id(), first.schemaId(), first.topic() + "-redefined", first.messageEncoding(),
                    first.metadata());
        }
    }

    private static Message message(int channel, long time) {
        return new Message(channel, time, time, time, "{}".getBytes(java.nio.charset.StandardCharsets.UTF_8));
    }

    private static byte[] file(List<McapRecord> records) {
        ByteSink sink = new ByteSink(1 << 16);
        sink.bytes(McapWriter.MAGIC);
        RecordCodec.write(sink, new Header("hostile", "spacetow-test"), false, false);
        for (McapRecord record : records) {
            RecordCodec.write(sink, record, false, false);
        }
        end(sink);
        return sink.toByteArray();
    }

    private static void end(ByteSink sink) {
        RecordCodec.write(sink, new DataEnd(0), false, false);
        RecordCodec.write(sink, new Footer(0, 0, 0), false, false);
        sink.bytes(McapWriter.MAGIC);
    }
}
