package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.function.UnaryOperator;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.mcap.Attachment;
import spacetow.mcap.Channel;
import spacetow.mcap.Header;
import spacetow.mcap.McapRecord;
import spacetow.mcap.McapStreamReader;
import spacetow.mcap.McapWriter;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.Message;
import spacetow.mcap.Metadata;
import spacetow.mcap.ReadOptions;
import spacetow.mcap.Schema;

/**
 * A damaged format-2 trace is one {@link TraceFormatException} naming the channel, the message
 * sequence and what was expected: a message that does not decode against its schema, a schema
 * that does not parse as a FileDescriptorSet, a missing required channel.
 */
class ProtobufTraceErrorsTest {
    @TempDir
    Path dir;

    private Path recorded() throws IOException {
        Path out = dir.resolve("good.mcap");
        Recorder.record(TraceFiles.pendulum(), List.of(), 30, RecordingOptions.defaults(), out);
        return out;
    }

    /** Copies {@code in}, passing every record through {@code change} (null drops it). */
    private Path rewrite(Path in, String name, UnaryOperator<McapRecord> change) throws IOException {
        Path out = dir.resolve(name);
        try (InputStream input = Files.newInputStream(in); OutputStream output = Files.newOutputStream(out);
                McapWriter writer = new McapWriter(output, McapWriterOptions.defaults())) {
            McapStreamReader reader = new McapStreamReader(input, ReadOptions.defaults());
            for (McapRecord r = reader.next(); r != null; r = reader.next()) {
                McapRecord c = change.apply(r);
                if (c instanceof Header h) {
                    writer.writeHeader(h);
                } else if (c instanceof Metadata m) {
                    writer.writeMetadata(m);
                } else if (c instanceof Schema s) {
                    writer.writeSchema(s);
                } else if (c instanceof Channel ch) {
                    writer.writeChannel(ch);
                } else if (c instanceof Message m) {
                    writer.writeMessage(m);
                } else if (c instanceof Attachment a) {
                    writer.writeAttachment(new Attachment(a.logTime(), a.createTime(), a.name(), a.mediaType(), a.data()));
                }
            }
        }
        return out;
    }

    /** The error of a whole read of {@code file}, which the overview (spacetow info) must give too. */
    private static String error(Path file) {
        String whole = assertThrows(TraceFormatException.class, () -> TraceReader.read(file)).getMessage();
        String overview = assertThrows(TraceFormatException.class,
                () -> TraceReader.overview(file, ReadOptions.defaults())).getMessage();
        assertEquals(whole, overview, "the overview refuses what the whole read refuses, alike");
        return whole;
    }

    @Test
    void aMessageThatDoesNotDecodeNamesItsChannelAndSequence() throws IOException {
        Path bad = rewrite(recorded(), "bad-message.mcap", r -> r instanceof Message m && m.channelId() == 2
                && m.sequence() == 17 ? new Message(2, 17, m.logTime(), m.publishTime(), new byte[] {(byte) 0xff, 1}) : r);
        String message = error(bad);
        assertTrue(message.startsWith("channel /state message sequence 17 does not decode as spacetow.State: "), message);
    }

    @Test
    void aSchemaThatDoesNotParseNamesItsChannel() throws IOException {
        Path bad = rewrite(recorded(), "bad-schema.mcap", r -> r instanceof Schema s && s.id() == 2
                ? new Schema(2, s.name(), s.encoding(), new byte[] {(byte) 0xff}) : r);
        String message = error(bad);
        assertTrue(message.startsWith("channel /state: its schema does not parse as a FileDescriptorSet: "), message);
    }

    @Test
    void aMissingRequiredChannelIsNamed() throws IOException {
        Path bad = rewrite(recorded(), "no-state.mcap", r -> r instanceof Channel c && c.id() == 2
                || r instanceof Message m && m.channelId() == 2 ? null : r);
        assertEquals("channel /state is missing, expected a spacetow.State channel (protobuf)", error(bad));
    }

    @Test
    void aMissingSceneFileIsNamed() throws IOException {
        Path bad = rewrite(recorded(), "no-attachment.mcap", r -> r instanceof Attachment ? null : r);
        assertEquals("the /scene message names source file pendulum.json but the trace has no attachment of that name,"
                + " expected the level or scene file", error(bad));
    }
}
