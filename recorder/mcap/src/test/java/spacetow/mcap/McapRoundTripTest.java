package spacetow.mcap;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

class McapRoundTripTest {
    @TempDir
    Path dir;

    static List<McapRecord> readAll(byte[] file) throws IOException {
        List<McapRecord> out = new ArrayList<>();
        McapStreamReader reader = new McapStreamReader(new ByteArrayInputStream(file));
        for (McapRecord r = reader.next(); r != null; r = reader.next()) {
            out.add(r);
        }
        return out;
    }

    static List<Message> messagesOf(List<McapRecord> records) {
        return records.stream().filter(r -> r instanceof Message).map(r -> (Message) r).collect(Collectors.toList());
    }

    private McapIndexedReader openIndexed(byte[] file) throws IOException {
        Path path = Files.write(dir.resolve("f" + System.identityHashCode(file) + ".mcap"), file);
        return McapIndexedReader.open(path);
    }

    @ParameterizedTest
    @EnumSource(Compression.class)
    void streamedReaderReturnsEveryMessageInOrder(Compression compression) throws IOException {
        byte[] file = SampleFiles.write(McapWriterOptions.builder().compression(compression).chunkSize(2048).build(), 600);
        List<McapRecord> records = readAll(file);
        assertEquals(SampleFiles.messages(600), messagesOf(records));
        assertTrue(records.get(0) instanceof Header);
        assertTrue(records.get(records.size() - 1) instanceof Footer);
        Statistics stats = (Statistics) records.stream().filter(r -> r instanceof Statistics).findFirst().orElseThrow();
        assertEquals(600, stats.messageCount());
        assertTrue(stats.chunkCount() > 5, "2 KiB chunks should split 600 messages, got " + stats.chunkCount());
        assertEquals(Map.of(1, 200L, 2, 200L, 3, 200L), stats.channelMessageCounts());
    }

    @ParameterizedTest
    @EnumSource(Compression.class)
    void indexedReaderFiltersByTopicAndTimeRange(Compression compression) throws IOException {
        byte[] file = SampleFiles.write(McapWriterOptions.builder().compression(compression).chunkSize(2048).build(), 600);
        try (McapIndexedReader reader = openIndexed(file)) {
            assertEquals(3, reader.summary().channels().size());
            assertEquals(600, reader.statistics().messageCount());
            long start = 1_000_000_000L + 100 * 1_000_000L;
            long end = 1_000_000_000L + 400 * 1_000_000L;
            List<MessageView> views = reader.readMessages(new MessageQuery(Set.of("/state", "/raw"), start, end));
            List<Message> expected = SampleFiles.messages(600).stream()
                    .filter(m -> m.channelId() != 2 && m.logTime() >= start && m.logTime() < end)
                    .collect(Collectors.toList());
            assertEquals(expected, views.stream().map(MessageView::message).collect(Collectors.toList()));
            assertEquals("Pose", views.get(0).schema() == null ? views.get(1).schema().name() : views.get(0).schema().name());
            assertEquals(1, reader.summary().attachmentIndexes().size());
            assertEquals("half way", new String(reader.readAttachment(reader.summary().attachmentIndexes().get(0)).data()));
            assertEquals("42", reader.readMetadata(reader.summary().metadataIndexes().get(0)).metadata().get("seed"));
        }
    }

    @Test
    void indexedReaderMergesOutOfOrderMessagesByLogTime() throws IOException {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (McapWriter writer = new McapWriter(bytes, McapWriterOptions.builder().chunkSize(100).build())) {
            writer.writeHeader(new Header("", ""));
            writer.writeChannel(SampleFiles.RAW);
            for (long t : new long[] {50, 10, 40, 20, 30, 5}) {
                writer.writeMessage(new Message(3, t, t, t, new byte[40]));
            }
        }
        try (McapIndexedReader reader = openIndexed(bytes.toByteArray())) {
            List<Long> times = reader.readMessages(MessageQuery.all()).stream().map(v -> v.message().logTime())
                    .collect(Collectors.toList());
            assertEquals(List.of(5L, 10L, 20L, 30L, 40L, 50L), times);
        }
    }

    @Test
    void indexedReaderScansFilesWithoutSummaryOrIndexes() throws IOException {
        McapWriterOptions bare = McapWriterOptions.builder().indexes(false).statistics(false).summaryOffsets(false)
                .repeatChannels(false).repeatSchemas(false).chunkSize(1024).build();
        for (McapWriterOptions options : List.of(bare, bare.toBuilder().chunked(false).build())) {
            byte[] file = SampleFiles.write(options, 90);
            try (McapIndexedReader reader = openIndexed(file)) {
                assertNull(reader.statistics());
                assertEquals(0, reader.footer().summaryStart());
                List<Message> got = reader.readMessages(new MessageQuery(Set.of("/events"), 0, MessageQuery.NO_END))
                        .stream().map(MessageView::message).collect(Collectors.toList());
                assertEquals(SampleFiles.messages(90).stream().filter(m -> m.channelId() == 2).collect(Collectors.toList()), got);
                assertEquals(1, reader.summary().attachmentIndexes().size());
            }
        }
    }

    @Test
    void sameInputGivesSameBytes() throws IOException {
        for (Compression c : Compression.values()) {
            McapWriterOptions options = McapWriterOptions.builder().compression(c).chunkSize(4096).build();
            assertArrayEquals(SampleFiles.write(options, 500), SampleFiles.write(options, 500));
        }
    }

    @Test
    void finishLeavesTheStreamOpenAndCloseClosesIt() throws IOException {
        class Tracking extends OutputStream {
            boolean closed;

            @Override
            public void write(int b) {
            }

            @Override
            public void close() {
                closed = true;
            }
        }
        Tracking out = new Tracking();
        McapWriter writer = new McapWriter(out, McapWriterOptions.defaults());
        writer.writeHeader(new Header("", ""));
        writer.finish();
        assertFalse(out.closed);
        writer.close();
        assertTrue(out.closed);
    }

    @Test
    void writerRejectsMisuseWithMessagesNamingTheValue() throws IOException {
        McapWriter writer = new McapWriter(new ByteArrayOutputStream(), McapWriterOptions.defaults());
        assertThrows(IllegalStateException.class, () -> writer.writeChannel(SampleFiles.RAW));
        writer.writeHeader(new Header("", ""));
        IllegalArgumentException noChannel = assertThrows(IllegalArgumentException.class,
                () -> writer.writeMessage(new Message(9, 0, 0, 0, new byte[0])));
        assertTrue(noChannel.getMessage().contains("channel 9"), noChannel.getMessage());
        IllegalArgumentException noSchema = assertThrows(IllegalArgumentException.class,
                () -> writer.writeChannel(SampleFiles.STATE));
        assertTrue(noSchema.getMessage().contains("schema 1"), noSchema.getMessage());
        assertThrows(IllegalArgumentException.class, () -> writer.writeSchema(new Schema(0, "x", "", new byte[0])));
        writer.writeChannel(SampleFiles.RAW);
        writer.writeChannel(SampleFiles.RAW);
        assertThrows(IllegalArgumentException.class,
                () -> writer.writeChannel(new Channel(3, 0, "/other", "bytes", Map.of())));
        assertThrows(IllegalArgumentException.class, () -> new Message(70000, 0, 0, 0, new byte[0]));
        assertThrows(IllegalArgumentException.class,
                () -> McapWriterOptions.builder().compression(Compression.ZSTD, 40).build());
    }

    @Test
    void corruptChunkFailsItsCrcWithOffsetAndValues() throws IOException {
        byte[] file = SampleFiles.write(McapWriterOptions.builder().compression(Compression.NONE).build(), 30);
        long chunkOffset;
        try (McapIndexedReader reader = openIndexed(file)) {
            chunkOffset = reader.summary().chunkIndexes().get(0).chunkStartOffset();
        }
        byte[] damaged = file.clone();
        damaged[(int) chunkOffset + 80] ^= 0x40;
        McapFormatException e = assertThrows(McapFormatException.class, () -> readAll(damaged));
        assertEquals("Chunk", e.recordType());
        assertEquals(chunkOffset, e.offset());
        assertTrue(e.getMessage().contains("CRC mismatch"), e.getMessage());
        assertNotNull(e.expected());
        assertNotNull(e.actual());
    }

    @Test
    void absurdRecordLengthFailsWithoutAllocatingIt() {
        byte[] file = new byte[8 + 9 + 8];
        System.arraycopy(McapWriter.MAGIC, 0, file, 0, 8);
        file[8] = Opcode.HEADER;
        for (int i = 0; i < 7; i++) {
            file[9 + i] = (byte) 0xFF;
        }
        file[16] = 0x0F;
        McapFormatException e = assertThrows(McapFormatException.class, () -> readAll(file));
        assertEquals("Header", e.recordType());
        file[16] = 0;
        file[15] = 0x7F;
        file[9] = 0;
        file[10] = 0;
        file[11] = 0;
        file[12] = 0x70;
        file[13] = 0;
        file[14] = 0;
        file[15] = 0;
        McapFormatException truncated = assertThrows(McapFormatException.class, () -> readAll(file));
        assertTrue(truncated.getMessage().contains("truncated"), truncated.getMessage());
    }

    @Test
    void unknownOpcodesAreSkipped() throws IOException {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        bytes.write(McapWriter.MAGIC);
        ByteSink sink = new ByteSink(64);
        RecordCodec.write(sink, new Header("p", "l"), false, true);
        sink.u8(0x80);
        sink.u64(3);
        sink.bytes(new byte[] {1, 2, 3});
        RecordCodec.write(sink, new DataEnd(0), false, true);
        RecordCodec.write(sink, new Footer(0, 0, 0), false, true);
        bytes.write(sink.toByteArray());
        bytes.write(McapWriter.MAGIC);
        List<McapRecord> records = readAll(bytes.toByteArray());
        assertEquals(List.of(new Header("p", "l"), new DataEnd(0), new Footer(0, 0, 0)), records);
    }

    @Test
    void messagesComeOutSortedWithTiesInFileOrder() throws IOException {
        byte[] file = SampleFiles.write(McapWriterOptions.builder().chunkSize(512).build(), 120);
        try (McapIndexedReader reader = openIndexed(file)) {
            List<MessageView> views = reader.readMessages(MessageQuery.all());
            assertEquals(120, views.size());
            List<MessageView> sorted = new ArrayList<>(views);
            sorted.sort(Comparator.comparingLong(v -> v.message().logTime()));
            assertEquals(sorted, views);
        }
    }
}
