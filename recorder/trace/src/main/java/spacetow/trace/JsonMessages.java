package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;

/** Reads the JSON messages of a format-1 trace into {@link TraceContents}. */
final class JsonMessages {
    private final TraceContents contents;

    JsonMessages(TraceContents contents) {
        this.contents = contents;
    }

    void add(String topic, byte[] data) {
        switch (topic) {
            case TraceFormat.SCENE -> scene(TraceJson.parse(data, "/scene message"));
            case TraceFormat.INPUT -> {
                String where = "/input message " + (contents.inputCount() + 1);
                JsonNode node = TraceJson.parse(data, where);
                contents.input(TraceJson.integer(node, "update", where), TraceJson.integer(node, "bits", where), where);
            }
            case TraceFormat.STATE -> state(TraceJson.parse(data, "/state message"));
            case TraceFormat.EVENTS -> {
                JsonNode node = TraceJson.parse(data, "/events message");
                contents.event(TraceJson.integer(node, "update", "/events message"), new String(data, StandardCharsets.UTF_8));
            }
            case TraceFormat.KEYFRAMES -> {
                JsonNode node = TraceJson.parse(data, "/keyframes message");
                contents.keyframe(TraceJson.integer(node, "update", "/keyframes message"), node);
            }
            default -> {
            }
        }
    }

    private void scene(JsonNode scene) {
        contents.sourceText = TraceJson.text(scene, "source", "/scene message");
        contents.sourceFile = TraceJson.text(scene, "sourceFile", "/scene message");
    }

    private void state(JsonNode node) {
        long update = TraceJson.integer(node, "update", "/state message");
        String where = "/state message of update " + update;
        long hash = DoubleBits.parse64(TraceJson.text(node, "hash", where), where + ".hash");
        List<BodyRow> rows = new ArrayList<>();
        for (JsonNode b : TraceJson.child(node, "bodies", where)) {
            String at = where + ".bodies[" + rows.size() + "]";
            double[] values = new double[BodyField.values().length];
            for (BodyField field : BodyField.values()) {
                values[field.ordinal()] = TraceJson.exact(b, field.key(), at);
            }
            rows.add(new BodyRow((int) TraceJson.integer(b, "id", at), TraceJson.text(b, "role", at),
                    TraceJson.text(b, "type", at), values));
        }
        contents.state(new StateRecord(update, hash, rows));
    }
}
