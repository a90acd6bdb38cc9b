package spacetow.trace;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.function.UnaryOperator;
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

/** Test traces made from others: a trace's records copied into a new file, each passed through an edit first. */
public final class McapRecordCopy {
    private McapRecordCopy() {
    }

    /**
     * Writes the header, metadata, schemas, channels, messages and attachments of {@code in} to {@code out} in
     * their order, each as {@code edit} returns it; a record it returns null for is left out.
     * Summary and index records are not copied: the writer makes its own.
     */
    public static void copy(Path in, Path out, UnaryOperator<McapRecord> edit) throws IOException {
        try (InputStream input = Files.newInputStream(in); OutputStream output = Files.newOutputStream(out);
                McapWriter writer = new McapWriter(output, McapWriterOptions.defaults())) {
            McapStreamReader reader = new McapStreamReader(input, ReadOptions.defaults());
            for (McapRecord r = reader.next(); r != null; r = reader.next()) {
                McapRecord edited = edit.apply(r);
                if (edited instanceof Header h) {
                    writer.writeHeader(h);
                } else if (edited instanceof Metadata m) {
                    writer.writeMetadata(m);
                } else if (edited instanceof Schema s) {
                    writer.writeSchema(s);
                } else if (edited instanceof Channel c) {
                    writer.writeChannel(c);
                } else if (edited instanceof Message m) {
                    writer.writeMessage(m);
                } else if (edited instanceof Attachment a) {
                    writer.writeAttachment(new Attachment(a.logTime(), a.createTime(), a.name(), a.mediaType(), a.data()));
                }
            }
            writer.finish();
        }
    }
}
