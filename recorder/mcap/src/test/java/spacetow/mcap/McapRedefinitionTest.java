package spacetow.mcap;

import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * A schema or channel id defined twice with different content makes the same messages mean two
 * things: every reader refuses it, naming the id, where, and both definitions.
 */
class McapRedefinitionTest {
    private static final String CHANNEL_1 = "channel 1 redefined differently in Channel at offset ";

    @Test
    void conflictInTheDataSectionIsRefusedByEveryReader() throws IOException {
        byte[] file = HostileFiles.conflictingChannelFile();
        McapFormatException streamed = assertThrows(McapFormatException.class,
                () -> McapLimitsTest.readAll(new McapStreamReader(new ByteArrayInputStream(file))));
        assertTrue(streamed.getMessage().startsWith(CHANNEL_1), streamed.getMessage());
        assertTrue(streamed.getMessage().endsWith("expected the earlier definition (topic \"/a\", schema 0, encoding"
                + " \"json\"), got topic \"/b\", schema 0, encoding \"json\""), streamed.getMessage());
        McapFormatException indexed = assertThrows(McapFormatException.class,
                () -> McapIndexedReader.open(new InMemoryChannel(file)));
        assertTrue(indexed.getMessage().startsWith(CHANNEL_1), indexed.getMessage());
        McapFormatException recovered = assertThrows(McapFormatException.class, () -> McapRecovery.recover(
                new InMemoryChannel(file), new ByteArrayOutputStream(), McapWriterOptions.defaults()));
        assertTrue(recovered.getMessage().startsWith(CHANNEL_1), recovered.getMessage());
        assertTrue(McapDoctorTest.check(file).problems().toString().contains("channel id 1 redefined"));
    }

    @Test
    void chunkDisagreeingWithTheSummaryIsRefusedWhenItIsRead() throws IOException {
        // The same length, so only the topic differs: the chunk says /stale where the summary says /state.
        byte[] file = SampleFiles.write(McapWriterOptions.builder().compression(Compression.NONE).crcs(false).build(), 30);
        int at = indexOf(file, "/state".getBytes(StandardCharsets.UTF_8));
        System.arraycopy("/stale".getBytes(StandardCharsets.UTF_8), 0, file, at, 6);
        try (McapIndexedReader reader = McapIndexedReader.open(new InMemoryChannel(file))) {
            McapFormatException e = assertThrows(McapFormatException.class, () -> reader.readMessages(MessageQuery.all()));
            assertTrue(e.getMessage().startsWith(CHANNEL_1), e.getMessage());
        }
        McapFormatException streamed = assertThrows(McapFormatException.class,
                () -> McapLimitsTest.readAll(new McapStreamReader(new ByteArrayInputStream(file))));
        assertTrue(streamed.getMessage().startsWith(CHANNEL_1), streamed.getMessage());
    }

    @Test
    void identicalRepeatsAreAccepted() throws IOException {
        byte[] file = SampleFiles.write(McapWriterOptions.builder().chunkSize(256).build(), 90);
        List<McapRecord> records = McapLimitsTest.readAll(new McapStreamReader(new ByteArrayInputStream(file)));
        assertTrue(records.stream().filter(r -> r instanceof Channel).count() > 3, "channels repeated in the summary");
    }

    @Test
    void echoedTopicIsCutToOneShortLine() throws IOException {
        String topic = "/" + "x".repeat(5000) + "\nsecond line";
        byte[] file = HostileFiles.graft(SampleFiles.write(McapWriterOptions.defaults(), 30),
                List.of(new Channel(1, 0, topic, "json", java.util.Map.of())));
        McapFormatException e = assertThrows(McapFormatException.class,
                () -> McapIndexedReader.open(new InMemoryChannel(file)));
        assertTrue(e.getMessage().length() < 400 && !e.getMessage().contains("\n"), e.getMessage());
    }

    private static int indexOf(byte[] haystack, byte[] needle) {
        outer:
        for (int i = 0; i <= haystack.length - needle.length; i++) {
            for (int j = 0; j < needle.length; j++) {
                if (haystack[i + j] != needle[j]) {
                    continue outer;
                }
            }
            return i;
        }
        throw new AssertionError("not found");
    }
}
