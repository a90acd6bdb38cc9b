package spacetow.mcap;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;

class McapRecoveryTest {
    /** Recovered bytes and report. */
    record Result(byte[] file, RecoveryReport report) {
    }

    static Result recover(byte[] input) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        RecoveryReport report = McapRecovery.recover(new InMemoryChannel(input), out,
                McapWriterOptions.builder().chunkSize(2048).build());
        return new Result(out.toByteArray(), report);
    }

    static List<Message> messages(byte[] file) throws IOException {
        return McapRoundTripTest.messagesOf(McapRoundTripTest.readAll(file));
    }

    @Test
    void intactFileIsRecoveredLosslessly() throws IOException {
        for (Compression c : Compression.values()) {
            byte[] file = SampleFiles.write(McapWriterOptions.builder().compression(c).chunkSize(1024).build(), 200);
            Result result = recover(file);
            assertTrue(result.report().lossless(), result.report().losses().toString());
            assertEquals(200, result.report().count("Message"));
            assertEquals(1, result.report().count("Attachment"));
            assertEquals(1, result.report().count("Metadata"));
            assertEquals(SampleFiles.messages(200), messages(result.file()));
            assertEquals(List.of(), McapDoctorTest.check(result.file()).problems());
        }
    }

    @Test
    void truncatedZstdFileKeepsEveryCompleteChunk() throws IOException {
        byte[] file = SampleFiles.write(McapWriterOptions.builder().chunkSize(1024).build(), 300);
        byte[] cut = Arrays.copyOf(file, file.length / 2);
        Result result = recover(cut);
        assertFalse(result.report().lossless());
        long got = result.report().count("Message");
        assertTrue(got > 50 && got < 300, "expected part of the messages, got " + got);
        assertEquals(SampleFiles.messages(300).subList(0, (int) got), messages(result.file()));
        assertTrue(result.report().losses().get(0).contains("damaged or truncated bytes at the end"),
                result.report().losses().toString());
        assertEquals(List.of(), McapDoctorTest.check(result.file()).problems());
    }

    @Test
    void chunkCutShortStillGivesBackTheMessagesAtItsStart() throws IOException {
        for (Compression c : new Compression[] {Compression.ZSTD, Compression.LZ4}) {
            byte[] file = SampleFiles.write(McapWriterOptions.builder().compression(c).build(), 2000);
            long chunk;
            long length;
            try (McapIndexedReader reader = McapIndexedReader.open(new InMemoryChannel(file))) {
                ChunkIndex last = reader.summary().chunkIndexes().get(reader.summary().chunkIndexes().size() - 1);
                chunk = last.chunkStartOffset();
                length = last.chunkLength();
            }
            Result result = recover(Arrays.copyOf(file, (int) (chunk + length * 3 / 4)));
            long got = result.report().count("Message");
            assertTrue(got > 100 && got < 2000, c + ": expected the messages at the start of the cut chunk, got " + got);
            assertEquals(SampleFiles.messages(2000).subList(0, (int) got), messages(result.file()));
            assertTrue(result.report().losses().stream().anyMatch(l -> l.contains("Chunk runs past the end of the file")),
                    result.report().losses().toString());
        }
    }

    @Test
    void truncatedUncompressedChunkGivesBackItsWholeMessages() throws IOException {
        byte[] file = SampleFiles.write(McapWriterOptions.builder().compression(Compression.NONE).build(), 100);
        long chunk = McapDoctorTest.chunkOffset(file);
        byte[] cut = Arrays.copyOf(file, (int) chunk + 2000);
        Result result = recover(cut);
        long got = result.report().count("Message");
        assertTrue(got > 10, "the intact messages of the cut chunk should come back, got " + got);
        assertEquals(SampleFiles.messages(100).subList(0, (int) got), messages(result.file()));
    }

    @Test
    void damagedChunkIsDroppedAndTheRestKept() throws IOException {
        byte[] file = SampleFiles.write(McapWriterOptions.builder().chunkSize(1024).build(), 300);
        long second;
        try (McapIndexedReader reader = McapIndexedReader.open(new InMemoryChannel(file))) {
            second = reader.summary().chunkIndexes().get(1).chunkStartOffset();
        }
        byte[] damaged = file.clone();
        damaged[(int) second + 70] ^= 0x55;
        Result result = recover(damaged);
        assertFalse(result.report().lossless());
        assertTrue(result.report().losses().stream().anyMatch(l -> l.startsWith("offset " + second) && l.contains("Chunk dropped")),
                result.report().losses().toString());
        assertTrue(result.report().losses().stream().anyMatch(l -> l.contains("Statistics count 300 messages")),
                result.report().losses().toString());
        long got = result.report().count("Message");
        assertTrue(got > 200 && got < 300, "got " + got);
    }

    @Test
    void missingSummaryIsRebuiltWithoutLoss() throws IOException {
        byte[] file = SampleFiles.write(McapWriterOptions.builder().chunkSize(1024).build(), 100);
        int dataEnd = (int) McapIndexedReader.open(new InMemoryChannel(file)).footer().summaryStart() - 13;
        Result result = recover(Arrays.copyOf(file, dataEnd));
        assertTrue(result.report().lossless(), result.report().losses().toString());
        assertTrue(result.report().notes().get(0).contains("no intact DataEnd"));
        assertEquals(SampleFiles.messages(100), messages(result.file()));
    }

    @Test
    void damageInTheSummaryLosesNoData() throws IOException {
        byte[] file = SampleFiles.write(McapWriterOptions.builder().chunkSize(1024).build(), 100);
        long summaryStart = McapIndexedReader.open(new InMemoryChannel(file)).footer().summaryStart();
        byte[] damaged = file.clone();
        damaged[(int) summaryStart + 3] = (byte) 0xEE; // the first summary record's length: framing broken
        Result result = recover(damaged);
        assertTrue(result.report().lossless(), result.report().losses().toString());
        assertTrue(result.report().notes().stream().anyMatch(n -> n.contains("of the summary section")),
                result.report().notes().toString());
        assertEquals(SampleFiles.messages(100), messages(result.file()));
    }

    @Test
    void garbageRecoversNothing() throws IOException {
        byte[] garbage = new byte[500];
        new java.util.Random(7).nextBytes(garbage);
        Result result = recover(garbage);
        assertTrue(result.report().nothingRecovered(), result.report().toString());
    }
}
