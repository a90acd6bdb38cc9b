package spacetow.mcap;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/** Deterministic sample recordings for tests: three channels (one schemaless), attachments, metadata. */
public final class SampleFiles {
    public static final Schema POSE = new Schema(1, "Pose", "jsonschema",
            "{\"type\":\"object\"}".getBytes(StandardCharsets.UTF_8));
    public static final Schema EVENT = new Schema(2, "Event", "jsonschema",
            "{\"type\":\"object\",\"properties\":{\"kind\":{\"type\":\"string\"}}}".getBytes(StandardCharsets.UTF_8));
    public static final Channel STATE = new Channel(1, 1, "/state", "json", Map.of("rate", "50", "frame", "world"));
    public static final Channel EVENTS = new Channel(2, 2, "/events", "json", Map.of());
    public static final Channel RAW = new Channel(3, 0, "/raw", "bytes", Map.of());

    private SampleFiles() {
    }

    /** {@code count} messages round-robin over the three channels; log time 1 ms apart, starting at 1 s. */
    public static List<Message> messages(int count) {
        List<Message> out = new ArrayList<>();
        for (int i = 0; i < count; i++) {
            int channel = 1 + i % 3;
            long time = 1_000_000_000L + i * 1_000_000L;
            byte[] data = channel == 3 ? new byte[] {(byte) i, (byte) (i >> 8), 7, 7}
                    : ("{\"step\":" + i + ",\"x\":" + (i * 0.25) + "}").getBytes(StandardCharsets.UTF_8);
            out.add(new Message(channel, i / 3, time, time - 10, data));
        }
        return out;
    }

    /** A complete file with {@code count} messages, one attachment and one metadata record. */
    public static byte[] write(McapWriterOptions options, int count) throws IOException {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (McapWriter writer = new McapWriter(bytes, options)) {
            writer.writeHeader(new Header("spacetow-test", "spacetow-mcap"));
            writer.writeSchema(POSE);
            writer.writeSchema(EVENT);
            writer.writeChannel(STATE);
            writer.writeChannel(EVENTS);
            writer.writeChannel(RAW);
            writer.writeMetadata(new Metadata("run", Map.of("seed", "42", "level", "1")));
            List<Message> messages = messages(count);
            for (int i = 0; i < messages.size(); i++) {
                writer.writeMessage(messages.get(i));
                if (i == messages.size() / 2) {
                    writer.writeAttachment(new Attachment(5, 6, "notes.txt", "text/plain",
                            "half way".getBytes(StandardCharsets.UTF_8)));
                }
            }
        }
        return bytes.toByteArray();
    }
}
