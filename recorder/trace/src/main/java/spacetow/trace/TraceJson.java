package spacetow.trace;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.StreamWriteFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import crappy.math.Vec2;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * JSON as traces write and read it. Messages are written field by field in a fixed order with
 * Jackson's own shortest-form double writer, which gives the same text on every JDK (the JDK's
 * {@code Double.toString} does not), so recording the same run twice gives the same bytes. Every
 * double field {@code f} has a sibling string field {@code fBits} with its raw bits; readers use
 * that one.
 */
final class TraceJson {
    static final JsonFactory FACTORY = JsonFactory.builder().enable(StreamWriteFeature.USE_FAST_DOUBLE_WRITER).build();
    static final ObjectMapper MAPPER = new ObjectMapper(FACTORY);

    private TraceJson() {
    }

    /** Writes {@code name} as a number and {@code nameBits} as its raw bits. */
    static void exact(JsonGenerator g, String name, double value) throws IOException {
        g.writeNumberField(name, value);
        g.writeStringField(name + "Bits", DoubleBits.hex(value));
    }

    /** Reads the exact value of double field {@code name} of {@code node} from its {@code nameBits} sibling. */
    static double exact(JsonNode node, String name, String where) {
        JsonNode bits = node.get(name + "Bits");
        return DoubleBits.parse(bits == null || !bits.isTextual() ? null : bits.asText(), where + "." + name + "Bits");
    }

    static long integer(JsonNode node, String name, String where) {
        JsonNode value = node.get(name);
        if (value == null || !value.canConvertToLong()) {
            throw new TraceFormatException(where + "." + name + " must be an integer but was "
                    + (value == null ? "missing" : value.toString()));
        }
        return value.asLong();
    }

    static String text(JsonNode node, String name, String where) {
        JsonNode value = node.get(name);
        if (value == null || !value.isTextual()) {
            throw new TraceFormatException(where + "." + name + " must be a string but was "
                    + (value == null ? "missing" : value.toString()));
        }
        return value.asText();
    }

    static JsonNode child(JsonNode node, String name, String where) {
        JsonNode value = node.get(name);
        if (value == null || value.isNull()) {
            throw new TraceFormatException(where + "." + name + " is missing");
        }
        return value;
    }

    static JsonNode parse(byte[] data, String where) {
        try {
            return MAPPER.readTree(data);
        } catch (IOException e) {
            throw new TraceFormatException(where + " is not valid JSON: " + e.getMessage(), e);
        }
    }

    /** The point a {x, xBits, y, yBits} object describes, from its bits. */
    static Vec2 point(JsonNode p, String where) {
        return new Vec2(TraceJson.exact(p, "x", where), TraceJson.exact(p, "y", where));
    }

    /** The constant of {@code type} whose lowercase name string field {@code name} holds. */
    static <E extends Enum<E>> E named(Class<E> type, JsonNode s, String name, String where) {
        String text = TraceJson.text(s, name, where);
        for (E value : type.getEnumConstants()) {
            if (value.name().toLowerCase(Locale.ROOT).equals(text)) {
                return value;
            }
        }
        List<String> known = new ArrayList<>();
        for (E value : type.getEnumConstants()) {
            known.add(value.name().toLowerCase(Locale.ROOT));
        }
        throw new TraceFormatException(where + "." + name + " must be one of " + known + " but was \"" + text + "\"");
    }

    /** Writes one JSON value into a reused buffer and hands back its bytes. */
    static final class Buffer {
        private final ByteArrayOutputStream bytes = new ByteArrayOutputStream(1 << 12);

        byte[] write(Body body) {
            bytes.reset();
            try (JsonGenerator g = FACTORY.createGenerator(bytes)) {
                body.write(g);
            } catch (IOException e) {
                throw new UncheckedIOException("cannot write JSON to memory", e);
            }
            return bytes.toByteArray();
        }
    }

    /** The writing of one JSON value. */
    interface Body {
        void write(JsonGenerator g) throws IOException;
    }
}
