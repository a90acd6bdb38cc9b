package spacetow.mcap;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.channels.SeekableByteChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;

class McapDoctorTest {
    static DoctorReport check(byte[] file) throws IOException {
        try (SeekableByteChannel channel = new InMemoryChannel(file)) {
            return McapDoctor.check(channel);
        }
    }

    @Test
    void acceptsEveryConformanceReferenceFile() throws IOException {
        int checked = 0;
        for (Path json : McapTestFiles.corpusJsonFiles()) {
            Path mcap = McapTestFiles.mcapFor(json);
            if (Files.exists(mcap)) {
                DoctorReport report = check(Files.readAllBytes(mcap));
                assertEquals(List.of(), report.problems(), mcap.toString());
                checked++;
            }
        }
        assertTrue(checked > 100);
    }

    @Test
    void acceptsWriterOutputWithEveryOptionMix() throws IOException {
        for (Compression c : Compression.values()) {
            for (boolean chunked : new boolean[] {true, false}) {
                McapWriterOptions full = McapWriterOptions.builder().compression(c).chunked(chunked).chunkSize(1500).build();
                McapWriterOptions bare = full.toBuilder().indexes(false).statistics(false).summaryOffsets(false)
                        .repeatSchemas(false).repeatChannels(false).crcs(false).build();
                for (McapWriterOptions options : List.of(full, bare)) {
                    DoctorReport report = check(SampleFiles.write(options, 300));
                    assertEquals(List.of(), report.problems(), options.toString());
                    assertEquals(300, report.messages());
                }
            }
        }
    }

    @Test
    void reportsCorruptChunkAndWrongStatisticsPrecisely() throws IOException {
        byte[] file = SampleFiles.write(McapWriterOptions.builder().compression(Compression.NONE).build(), 30);
        byte[] damaged = file.clone();
        long chunkOffset = chunkOffset(file);
        damaged[(int) chunkOffset + 90] ^= 1;
        DoctorReport report = check(damaged);
        assertFalse(report.ok());
        assertTrue(report.problems().get(0).startsWith("CRC mismatch in Chunk at offset " + chunkOffset + ": expected uncompressed_crc"),
                report.problems().toString());

        byte[] counted = file.clone();
        int stats = (int) groupStart(file, Opcode.STATISTICS);
        counted[stats + 9] = 31; // low byte of message_count, the first field
        DoctorReport statsReport = check(counted);
        assertTrue(statsReport.problems().contains("Statistics: message_count 31, counted 30"),
                statsReport.problems().toString());
        assertTrue(statsReport.problems().stream().anyMatch(p -> p.contains("CRC mismatch: summary_crc")),
                statsReport.problems().toString());
    }

    @Test
    void reportsTruncationAndMissingFooter() throws IOException {
        byte[] file = SampleFiles.write(McapWriterOptions.defaults(), 30);
        byte[] cut = java.util.Arrays.copyOf(file, file.length - 50);
        DoctorReport report = check(cut);
        assertFalse(report.ok());
        assertTrue(report.problems().stream().anyMatch(p -> p.contains("runs past the end of the file")
                || p.contains("truncated")), report.problems().toString());
        assertTrue(report.problems().contains("offset " + cut.length + ": file: the file ends without a Footer record"),
                report.problems().toString());
    }

    @Test
    void reportsIndexesThatDisagreeWithTheirRecords() throws IOException {
        byte[] file = SampleFiles.write(McapWriterOptions.builder().chunkSize(1024).build(), 60);
        long chunk = chunkOffset(file);
        long start;
        try (McapIndexedReader reader = McapIndexedReader.open(new InMemoryChannel(file))) {
            start = reader.summary().chunkIndexes().get(0).messageStartTime();
        }
        int chunkIndex = (int) groupStart(file, Opcode.CHUNK_INDEX);
        byte[] damaged = file.clone();
        damaged[chunkIndex + 9] ^= 1; // low byte of the first ChunkIndex's message_start_time
        DoctorReport report = check(damaged);
        assertTrue(report.problems().contains("ChunkIndex for offset " + chunk + ": message_start_time " + (start ^ 1)
                + " but the record has " + start), report.problems().toString());

        byte[] badIndex = file.clone();
        long indexOffset;
        try (McapIndexedReader reader = McapIndexedReader.open(new InMemoryChannel(file))) {
            indexOffset = reader.summary().chunkIndexes().get(1).messageIndexOffsets().get(1);
        }
        badIndex[(int) indexOffset + 9 + 2 + 4 + 8] ^= 4; // first entry's offset into the chunk
        DoctorReport indexReport = check(badIndex);
        assertTrue(indexReport.problems().stream().anyMatch(p -> p.startsWith("offset " + indexOffset
                + ": MessageIndex: entry 0 ")), indexReport.problems().toString());
    }

    static long chunkOffset(byte[] file) throws IOException {
        try (McapIndexedReader reader = McapIndexedReader.open(new InMemoryChannel(file))) {
            return reader.summary().chunkIndexes().get(0).chunkStartOffset();
        }
    }

    static long groupStart(byte[] file, int opcode) throws IOException {
        try (McapIndexedReader reader = McapIndexedReader.open(new InMemoryChannel(file))) {
            return reader.summary().summaryOffsets().stream().filter(o -> o.groupOpcode() == opcode).findFirst()
                    .orElseThrow().groupStart();
        }
    }
}
