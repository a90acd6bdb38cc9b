package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import com.google.protobuf.InvalidProtocolBufferException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import spacetow.trace.proto.Body;
import spacetow.trace.proto.Contacts;
import spacetow.trace.proto.Event;
import spacetow.trace.proto.Input;
import spacetow.trace.proto.Keyframe;
import spacetow.trace.proto.Scene;
import spacetow.trace.proto.State;

/**
 * Reads the Protobuf messages of a format-2 trace into {@link TraceContents}: states keep their
 * doubles' bits, events become the JSON text a format-1 trace holds for them, keyframes the same
 * JSON objects. A message that does not decode is a {@link TraceFormatException} naming its
 * channel, sequence number and the message type expected.
 */
final class ProtobufMessages {
    private final TraceContents contents;
    private final TraceJson.Buffer json = new TraceJson.Buffer();
    private Scene scene;

    ProtobufMessages(TraceContents contents) {
        this.contents = contents;
    }

    /** The {@code /scene} message, once read (the source file is the attachment it names). */
    Scene scene() {
        return scene;
    }

    void add(String topic, long sequence, byte[] data) {
        try {
            switch (topic) {
                case TraceFormat.SCENE -> scene = Scene.parseFrom(data);
                case TraceFormat.INPUT -> {
                    Input input = Input.parseFrom(data);
                    contents.input(input.getUpdate(), input.getBits(), where(topic, sequence));
                }
                case TraceFormat.STATE -> state(State.parseFrom(data));
                case TraceFormat.EVENTS -> event(Event.parseFrom(data), where(topic, sequence));
                case TraceFormat.KEYFRAMES -> keyframe(Keyframe.parseFrom(data), where(topic, sequence));
                case TraceFormat.CONTACTS -> {
                    Contacts message = Contacts.parseFrom(data);
                    contents.contacts(message.getUpdate(), ContactProto.decode(message));
                }
                default -> {
                }
            }
        } catch (InvalidProtocolBufferException e) {
            throw new TraceFormatException(where(topic, sequence) + " does not decode as "
                    + TraceChannel.ofTopic(topic).schemaName + ": " + e.getMessage(), e);
        }
    }

    static String where(String topic, long sequence) {
        return "channel " + topic + " message sequence " + sequence;
    }

    private void state(State message) {
        List<BodyRow> rows = new ArrayList<>(message.getBodiesCount());
        for (Body b : message.getBodiesList()) {
            double[] values = {b.getX(), b.getY(), b.getAngle(), b.getVx(), b.getVy(), b.getAngularVelocity()};
            rows.add(new BodyRow(b.getId(), b.getRole(), typeName(b.getType()), values));
        }
        contents.state(new StateRecord(message.getUpdate(), message.getHash(), rows));
    }

    private static String typeName(spacetow.trace.proto.BodyType type) {
        return switch (type) {
            case STATIC -> "static";
            case DYNAMIC -> "dynamic";
            case KINEMATIC -> "kinematic";
            case UNRECOGNIZED -> "unknown";
        };
    }

    private void event(Event event, String where) {
        List<EventJson.Field> fields = EventProto.fields(event, where);
        byte[] text = json.write(g -> EventJson.write(g, event.getUpdate(), event.getKind(), fields));
        contents.event(event.getUpdate(), new String(text, StandardCharsets.UTF_8));
    }

    /**
     * The keyframe as format 1 holds it, {update, hash, world, session?}: from the typed fields, or
     * from the JSON text of a trace written before them.
     */
    private void keyframe(Keyframe keyframe, String where) {
        StringBuilder text = new StringBuilder("{\"update\":").append(keyframe.getUpdate())
                .append(",\"hash\":\"").append(DoubleBits.hex64(keyframe.getHash())).append("\",\"world\":");
        if (keyframe.hasWorld()) {
            text.append(utf8(json.write(g -> KeyframeWorldProto.writeJson(g, keyframe.getWorld(), where + ".world"))));
            if (keyframe.hasSession()) {
                text.append(",\"session\":").append(utf8(json.write(g -> KeyframeSessionProto.writeJson(g,
                        keyframe.getSession()))));
            }
        } else {
            text.append(keyframe.getWorldJson());
            if (!keyframe.getSessionJson().isEmpty()) {
                text.append(",\"session\":").append(keyframe.getSessionJson());
            }
        }
        JsonNode node = TraceJson.parse(text.append('}').toString().getBytes(StandardCharsets.UTF_8),
                where + (keyframe.hasWorld() ? "" : " (world_json, session_json)"));
        contents.keyframe(keyframe.getUpdate(), node);
    }

    private static String utf8(byte[] bytes) {
        return new String(bytes, StandardCharsets.UTF_8);
    }
}
