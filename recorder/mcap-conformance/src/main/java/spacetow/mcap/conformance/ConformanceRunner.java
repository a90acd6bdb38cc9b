package spacetow.mcap.conformance;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.util.ArrayList;
import java.util.List;
import spacetow.mcap.Attachment;
import spacetow.mcap.Channel;
import spacetow.mcap.Compression;
import spacetow.mcap.Header;
import spacetow.mcap.McapRecord;
import spacetow.mcap.McapStreamReader;
import spacetow.mcap.McapWriter;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.Message;
import spacetow.mcap.MessageIndex;
import spacetow.mcap.Metadata;
import spacetow.mcap.Schema;

/**
 * The two conformance tests every official MCAP library runs. Streamed read: every record of a
 * file except MessageIndex, chunks expanded, in the suite's JSON form. Write: a variant's data
 * records fed to the writer with the variant's features, no compression and every CRC on.
 */
public final class ConformanceRunner {
    private ConformanceRunner() {
    }

    /** The streamed-reader result for the file on {@code in}, as a conformance document. */
    public static ObjectNode read(InputStream in) throws IOException {
        List<McapRecord> records = new ArrayList<>();
        McapStreamReader reader = new McapStreamReader(in);
        for (McapRecord record = reader.next(); record != null; record = reader.next()) {
            if (!(record instanceof MessageIndex)) {
                records.add(record);
            }
        }
        return ConformanceJson.document(records);
    }

    /** Writer options for a variant's feature codes (ch, mx, chx, st, rsh, rch, ax, mdx, sum, pad). */
    public static McapWriterOptions options(List<String> features) {
        for (String feature : features) {
            if (!List.of("ch", "mx", "chx", "st", "rsh", "rch", "ax", "mdx", "sum", "pad").contains(feature)) {
                throw new IllegalArgumentException("unknown conformance feature \"" + feature + "\"");
            }
        }
        return McapWriterOptions.builder()
                .compression(Compression.NONE)
                .crcs(true)
                .chunked(features.contains("ch"))
                .messageIndexes(features.contains("mx"))
                .chunkIndexes(features.contains("chx"))
                .statistics(features.contains("st"))
                .repeatSchemas(features.contains("rsh"))
                .repeatChannels(features.contains("rch"))
                .attachmentIndexes(features.contains("ax"))
                .metadataIndexes(features.contains("mdx"))
                .summaryOffsets(features.contains("sum"))
                .padRecords(features.contains("pad"))
                .build();
    }

    /** Writes the file of the variant described by {@code document} to {@code out} (left open). */
    public static void write(JsonNode document, OutputStream out) throws IOException {
        McapWriter writer = new McapWriter(out, options(ConformanceJson.features(document)));
        for (McapRecord record : ConformanceJson.dataRecords(document)) {
            if (record instanceof Header header) {
                writer.writeHeader(header);
            } else if (record instanceof Schema schema) {
                writer.writeSchema(schema);
            } else if (record instanceof Channel channel) {
                writer.writeChannel(channel);
            } else if (record instanceof Message message) {
                writer.writeMessage(message);
            } else if (record instanceof Attachment attachment) {
                writer.writeAttachment(attachment);
            } else if (record instanceof Metadata metadata) {
                writer.writeMetadata(metadata);
            }
        }
        writer.finish();
    }
}
