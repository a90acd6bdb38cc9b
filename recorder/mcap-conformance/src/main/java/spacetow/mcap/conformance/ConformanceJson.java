package spacetow.mcap.conformance;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import spacetow.mcap.Attachment;
import spacetow.mcap.AttachmentIndex;
import spacetow.mcap.Channel;
import spacetow.mcap.Chunk;
import spacetow.mcap.ChunkIndex;
import spacetow.mcap.DataEnd;
import spacetow.mcap.Footer;
import spacetow.mcap.Header;
import spacetow.mcap.McapRecord;
import spacetow.mcap.Message;
import spacetow.mcap.MessageIndex;
import spacetow.mcap.Metadata;
import spacetow.mcap.MetadataIndex;
import spacetow.mcap.Schema;
import spacetow.mcap.Statistics;
import spacetow.mcap.SummaryOffset;

/**
 * The JSON form of the MCAP conformance suite: {@code {"records": [{"type": T, "fields": [[name,
 * value], ...]}]}} with fields in name order, integers as decimal strings, byte arrays as lists of
 * decimal strings and maps as objects. Converts records to that form and, for the data records a
 * writer is fed (Header, Schema, Channel, Message, Attachment, Metadata), back.
 */
public final class ConformanceJson {
    private static final JsonNodeFactory NODES = JsonNodeFactory.instance;
    static final ObjectMapper MAPPER = new ObjectMapper();

    private ConformanceJson() {
    }

    /** {@code {"records": [...]}} for the given records. */
    public static ObjectNode document(List<McapRecord> records) {
        ObjectNode root = NODES.objectNode();
        ArrayNode array = root.putArray("records");
        for (McapRecord record : records) {
            array.add(record(record));
        }
        return root;
    }

    /** One record as {@code {"type": ..., "fields": [...]}}. */
    public static ObjectNode record(McapRecord record) {
        Map<String, JsonNode> fields = new TreeMap<>();
        String type = fields(record, fields);
        ObjectNode node = NODES.objectNode();
        node.put("type", type);
        ArrayNode list = node.putArray("fields");
        fields.forEach((name, value) -> list.addArray().add(name).add(value));
        return node;
    }

    private static String fields(McapRecord record, Map<String, JsonNode> f) {
        if (record instanceof Header h) {
            f.put("library", text(h.library()));
            f.put("profile", text(h.profile()));
            return "Header";
        } else if (record instanceof Footer r) {
            f.put("summary_crc", number(r.summaryCrc()));
            f.put("summary_offset_start", number(r.summaryOffsetStart()));
            f.put("summary_start", number(r.summaryStart()));
            return "Footer";
        } else if (record instanceof Schema s) {
            f.put("data", bytes(s.data()));
            f.put("encoding", text(s.encoding()));
            f.put("id", number(s.id()));
            f.put("name", text(s.name()));
            return "Schema";
        } else if (record instanceof Channel c) {
            f.put("id", number(c.id()));
            f.put("message_encoding", text(c.messageEncoding()));
            f.put("metadata", stringMap(c.metadata()));
            f.put("schema_id", number(c.schemaId()));
            f.put("topic", text(c.topic()));
            return "Channel";
        } else if (record instanceof Message m) {
            f.put("channel_id", number(m.channelId()));
            f.put("data", bytes(m.data()));
            f.put("log_time", number(m.logTime()));
            f.put("publish_time", number(m.publishTime()));
            f.put("sequence", number(m.sequence()));
            return "Message";
        } else if (record instanceof Chunk c) {
            f.put("compression", text(c.compression()));
            f.put("message_end_time", number(c.messageEndTime()));
            f.put("message_start_time", number(c.messageStartTime()));
            f.put("records", bytes(c.records()));
            f.put("uncompressed_crc", number(c.uncompressedCrc()));
            f.put("uncompressed_size", number(c.uncompressedSize()));
            return "Chunk";
        } else if (record instanceof MessageIndex m) {
            f.put("channel_id", number(m.channelId()));
            ArrayNode entries = NODES.arrayNode();
            for (int i = 0; i < m.size(); i++) {
                entries.addArray().add(number(m.logTimes()[i])).add(number(m.offsets()[i]));
            }
            f.put("records", entries);
            return "MessageIndex";
        } else if (record instanceof ChunkIndex c) {
            f.put("chunk_length", number(c.chunkLength()));
            f.put("chunk_start_offset", number(c.chunkStartOffset()));
            f.put("compressed_size", number(c.compressedSize()));
            f.put("compression", text(c.compression()));
            f.put("message_end_time", number(c.messageEndTime()));
            f.put("message_index_length", number(c.messageIndexLength()));
            f.put("message_index_offsets", numberMap(c.messageIndexOffsets()));
            f.put("message_start_time", number(c.messageStartTime()));
            f.put("uncompressed_size", number(c.uncompressedSize()));
            return "ChunkIndex";
        } else if (record instanceof Attachment a) {
            f.put("create_time", number(a.createTime()));
            f.put("data", bytes(a.data()));
            f.put("log_time", number(a.logTime()));
            f.put("media_type", text(a.mediaType()));
            f.put("name", text(a.name()));
            return "Attachment";
        } else if (record instanceof AttachmentIndex a) {
            f.put("create_time", number(a.createTime()));
            f.put("data_size", number(a.dataSize()));
            f.put("length", number(a.length()));
            f.put("log_time", number(a.logTime()));
            f.put("media_type", text(a.mediaType()));
            f.put("name", text(a.name()));
            f.put("offset", number(a.offset()));
            return "AttachmentIndex";
        } else if (record instanceof Statistics s) {
            f.put("attachment_count", number(s.attachmentCount()));
            f.put("channel_count", number(s.channelCount()));
            f.put("channel_message_counts", numberMap(s.channelMessageCounts()));
            f.put("chunk_count", number(s.chunkCount()));
            f.put("message_count", number(s.messageCount()));
            f.put("message_end_time", number(s.messageEndTime()));
            f.put("message_start_time", number(s.messageStartTime()));
            f.put("metadata_count", number(s.metadataCount()));
            f.put("schema_count", number(s.schemaCount()));
            return "Statistics";
        } else if (record instanceof Metadata m) {
            f.put("metadata", stringMap(m.metadata()));
            f.put("name", text(m.name()));
            return "Metadata";
        } else if (record instanceof MetadataIndex m) {
            f.put("length", number(m.length()));
            f.put("name", text(m.name()));
            f.put("offset", number(m.offset()));
            return "MetadataIndex";
        } else if (record instanceof SummaryOffset s) {
            f.put("group_length", number(s.groupLength()));
            f.put("group_opcode", number(s.groupOpcode()));
            f.put("group_start", number(s.groupStart()));
            return "SummaryOffset";
        } else if (record instanceof DataEnd d) {
            f.put("data_section_crc", number(d.dataSectionCrc()));
            return "DataEnd";
        }
        throw new IllegalStateException("unhandled record " + record);
    }

    private static JsonNode text(String value) {
        return NODES.textNode(value);
    }

    private static JsonNode number(long unsigned) {
        return NODES.textNode(Long.toUnsignedString(unsigned));
    }

    private static JsonNode bytes(byte[] data) {
        ArrayNode array = NODES.arrayNode(data.length);
        for (byte b : data) {
            array.add(Integer.toString(b & 0xFF));
        }
        return array;
    }

    private static JsonNode stringMap(Map<String, String> map) {
        ObjectNode node = NODES.objectNode();
        new TreeMap<>(map).forEach(node::put);
        return node;
    }

    private static JsonNode numberMap(Map<Integer, Long> map) {
        ObjectNode node = NODES.objectNode();
        new TreeMap<>(map).forEach((key, value) -> node.set(Integer.toString(key), number(value)));
        return node;
    }

    /**
     * The data records of a conformance document, in order, as the writer is fed them: Header,
     * Schema, Channel, Message, Attachment and Metadata; every other record type is left out.
     *
     * @throws IllegalArgumentException naming the record index and field when the document is malformed
     */
    public static List<McapRecord> dataRecords(JsonNode document) {
        List<McapRecord> out = new ArrayList<>();
        JsonNode records = document.path("records");
        if (!records.isArray()) {
            throw new IllegalArgumentException("conformance document has no \"records\" array");
        }
        for (int i = 0; i < records.size(); i++) {
            JsonNode record = records.get(i);
            Fields f = new Fields(i, record);
            switch (record.path("type").asText()) {
                case "Header" -> out.add(new Header(f.text("profile"), f.text("library")));
                case "Schema" -> out.add(new Schema((int) f.number("id"), f.text("name"), f.text("encoding"),
                        f.bytes("data")));
                case "Channel" -> out.add(new Channel((int) f.number("id"), (int) f.number("schema_id"),
                        f.text("topic"), f.text("message_encoding"), f.stringMap("metadata")));
                case "Message" -> out.add(new Message((int) f.number("channel_id"), f.number("sequence"),
                        f.number("log_time"), f.number("publish_time"), f.bytes("data")));
                case "Attachment" -> out.add(new Attachment(f.number("log_time"), f.number("create_time"),
                        f.text("name"), f.text("media_type"), f.bytes("data")));
                case "Metadata" -> out.add(new Metadata(f.text("name"), f.stringMap("metadata")));
                default -> {
                    // Summary and index records follow from the writer's options, not from the input.
                }
            }
        }
        return out;
    }

    /** The variant's feature codes, from {@code meta.variant.features}. */
    public static List<String> features(JsonNode document) {
        List<String> out = new ArrayList<>();
        for (JsonNode feature : document.path("meta").path("variant").path("features")) {
            out.add(feature.asText());
        }
        return out;
    }

    /** Field access for one record of a conformance document, with errors naming record and field. */
    private static final class Fields {
        private final int index;
        private final Map<String, JsonNode> values = new LinkedHashMap<>();

        Fields(int index, JsonNode record) {
            this.index = index;
            for (JsonNode pair : record.path("fields")) {
                values.put(pair.path(0).asText(), pair.path(1));
            }
        }

        private JsonNode get(String name) {
            JsonNode value = values.get(name);
            if (value == null) {
                throw new IllegalArgumentException("record " + index + ": missing field " + name);
            }
            return value;
        }

        String text(String name) {
            return get(name).asText();
        }

        long number(String name) {
            String text = get(name).asText();
            try {
                return Long.parseUnsignedLong(text);
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("record " + index + ": field " + name
                        + " must be an unsigned decimal integer but was \"" + text + "\"");
            }
        }

        byte[] bytes(String name) {
            JsonNode array = get(name);
            byte[] out = new byte[array.size()];
            for (int i = 0; i < out.length; i++) {
                int value = Integer.parseInt(array.get(i).asText());
                if (value < 0 || value > 255) {
                    throw new IllegalArgumentException("record " + index + ": field " + name + "[" + i
                            + "] must be in 0..255 but was " + value);
                }
                out[i] = (byte) value;
            }
            return out;
        }

        Map<String, String> stringMap(String name) {
            Map<String, String> out = new TreeMap<>();
            get(name).properties().forEach(e -> out.put(e.getKey(), e.getValue().asText()));
            return out;
        }
    }
}
