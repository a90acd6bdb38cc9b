package spacetow.cli;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.StreamWriteFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.StringWriter;
import java.io.UncheckedIOException;

/**
 * The {@code --json} reports' writer: one pretty-printed object with keys in the order the code
 * writes them (each command's shape is in docs/golden.md, "JSON reports"), numbers in the
 * shortest round-trip form that reads the same on every JDK.
 */
final class JsonText {
    private static final JsonFactory FACTORY = JsonFactory.builder().enable(StreamWriteFeature.USE_FAST_DOUBLE_WRITER)
            .build();
    /** Binds the factory to a codec, so trees (a trace's JSON metadata) can be written too. */
    private static final ObjectMapper CODEC = new ObjectMapper(FACTORY);

    /** What writes the object's fields (between its braces). */
    interface Fields {
        void write(JsonGenerator g) throws IOException;
    }

    private JsonText() {
    }

    static String object(Fields fields) {
        StringWriter out = new StringWriter();
        try (JsonGenerator g = CODEC.getFactory().createGenerator(out)) {
            g.useDefaultPrettyPrinter();
            g.writeStartObject();
            fields.write(g);
            g.writeEndObject();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write a JSON report", e);
        }
        return out + "\n";
    }

    /** A string field, or null. */
    static void string(JsonGenerator g, String name, String value) throws IOException {
        if (value == null) {
            g.writeNullField(name);
        } else {
            g.writeStringField(name, value);
        }
    }
}
