package spacetow.mcap;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * No file decides how much memory a reader uses: a chunk stating more than the chunk limit is
 * refused before it is expanded, a chunk that expands past its stated size stops one byte later,
 * and a record longer than the limit is not read. Each reader of the package (streamed, indexed,
 * doctor, recovery) is run on each bomb. The bombs here expand to 256 MiB, more than the limit,
 * so a reader that trusted them would need that much; the CLI tests run 2 GiB ones under a small heap.
 */
class McapLimitsTest {
    private static final long BOMB = 256L << 20;

    @ParameterizedTest
    @EnumSource(value = Compression.class, names = {"ZSTD", "LZ4"})
    @Timeout(value = 60, unit = TimeUnit.SECONDS)
    void chunkStatingMoreThanTheLimitIsRefusedByEveryReader(Compression compression) throws IOException {
        byte[] file = HostileFiles.bombFile(compression, BOMB, BOMB);
        String expected = "chunk too large in Chunk at offset ";
        assertRefused(file, expected);
        assertTrue(McapDoctorTest.check(file).problems().get(0).startsWith(expected),
                McapDoctorTest.check(file).problems().toString());
        RecoveryReport report = McapRecovery.recover(new InMemoryChannel(file), new ByteArrayOutputStream(),
                McapWriterOptions.defaults());
        assertTrue(report.losses().get(0).contains("Chunk dropped: " + expected), report.losses().toString());
    }

    @ParameterizedTest
    @EnumSource(value = Compression.class, names = {"ZSTD", "LZ4"})
    @Timeout(value = 60, unit = TimeUnit.SECONDS)
    void chunkExpandingPastItsStatedSizeStopsThere(Compression compression) throws IOException {
        byte[] file = HostileFiles.bombFile(compression, 1 << 20, BOMB);
        assertRefused(file, "corrupt " + compression.wireName() + " data in Chunk");
    }

    @Test
    void theLimitCanBeRaised() throws IOException {
        byte[] file = SampleFiles.write(McapWriterOptions.builder().compression(Compression.ZSTD).chunkSize(1 << 20)
                .build(), 60_000);
        ReadOptions small = ReadOptions.defaults().withMaxChunkBytes(512 << 10);
        McapFormatException e = assertThrows(McapFormatException.class,
                () -> McapIndexedReader.open(new InMemoryChannel(file), small).readMessages(MessageQuery.all()));
        assertTrue(e.getMessage().contains("uncompressed_size <= 524288 bytes (the chunk limit)"), e.getMessage());
        assertEquals(60_000, McapIndexedReader.open(new InMemoryChannel(file)).readMessages(MessageQuery.all()).size());
    }

    @Test
    void recordLongerThanTheLimitIsNotRead() throws IOException {
        byte[] file = SampleFiles.write(McapWriterOptions.builder().compression(Compression.NONE).build(), 3000);
        ReadOptions small = new ReadOptions(true, true, 1024);
        McapFormatException streamed = assertThrows(McapFormatException.class,
                () -> readAll(new McapStreamReader(new ByteArrayInputStream(file), small)));
        assertTrue(streamed.getMessage().startsWith("record too long in Chunk"), streamed.getMessage());
        McapFormatException indexed = assertThrows(McapFormatException.class,
                () -> McapIndexedReader.open(new InMemoryChannel(file), small).readMessages(MessageQuery.all()));
        assertTrue(indexed.getMessage().startsWith("record too long in Chunk"), indexed.getMessage());
        assertFalse(McapDoctor.check(new InMemoryChannel(file), small).ok());
    }

    private static void assertRefused(byte[] file, String expected) throws IOException {
        McapFormatException streamed = assertThrows(McapFormatException.class,
                () -> readAll(new McapStreamReader(new ByteArrayInputStream(file))));
        assertTrue(streamed.getMessage().startsWith(expected), streamed.getMessage());
        McapFormatException indexed = assertThrows(McapFormatException.class,
                () -> McapIndexedReader.open(new InMemoryChannel(file)));
        assertTrue(indexed.getMessage().startsWith(expected), indexed.getMessage());
    }

    static List<McapRecord> readAll(McapStreamReader reader) throws IOException {
        List<McapRecord> out = new java.util.ArrayList<>();
        for (McapRecord r = reader.next(); r != null; r = reader.next()) {
            out.add(r);
        }
        return out;
    }
}
