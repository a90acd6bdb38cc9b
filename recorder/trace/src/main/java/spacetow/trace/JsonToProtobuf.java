package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import crappy.math.Vec2;
import java.util.Iterator;
import java.util.Locale;
import java.util.Map;
import spacetow.trace.proto.Body;
import spacetow.trace.proto.Circle;
import spacetow.trace.proto.Edge;
import spacetow.trace.proto.Event;
import spacetow.trace.proto.EventField;
import spacetow.trace.proto.Input;
import spacetow.trace.proto.Keyframe;
import spacetow.trace.proto.Line;
import spacetow.trace.proto.Point;
import spacetow.trace.proto.Polygon;
import spacetow.trace.proto.Scene;
import spacetow.trace.proto.SceneBody;
import spacetow.trace.proto.State;

/**
 * One format-1 message (JSON) as its format-2 message (Protobuf), for {@link TraceUpgrade}.
 * Doubles are taken from their {@code Bits} fields, so every value keeps its bits; an event's
 * fields keep their order, so it reads back as the same JSON text.
 */
final class JsonToProtobuf {
    private JsonToProtobuf() {
    }

    static byte[] convert(String topic, JsonNode node, String where) {
        return switch (topic) {
            case TraceFormat.INPUT -> input(node, where);
            case TraceFormat.STATE -> state(node, where);
            case TraceFormat.EVENTS -> event(node, where);
            case TraceFormat.SCENE -> scene(node, where);
            case TraceFormat.KEYFRAMES -> keyframe(node, where);
            default -> throw new IllegalArgumentException("not a trace topic: " + topic);
        };
    }

    private static byte[] input(JsonNode node, String where) {
        int bits = (int) TraceJson.integer(node, "bits", where);
        return Input.newBuilder().setUpdate(TraceJson.integer(node, "update", where)).setBits(bits)
                .setLeft((bits & 1) != 0).setRight((bits & 2) != 0).setThrust((bits & 4) != 0)
                .setTow((bits & 8) != 0).setOther((bits & 16) != 0).build().toByteArray();
    }

    private static byte[] state(JsonNode node, String where) {
        State.Builder state = State.newBuilder().setUpdate(TraceJson.integer(node, "update", where))
                .setHash(DoubleBits.parse64(TraceJson.text(node, "hash", where), where + ".hash"));
        int i = 0;
        for (JsonNode b : TraceJson.child(node, "bodies", where)) {
            String at = where + ".bodies[" + i++ + "]";
            state.addBodies(Body.newBuilder().setId((int) TraceJson.integer(b, "id", at))
                    .setRole(TraceJson.text(b, "role", at)).setTypeValue(type(TraceJson.text(b, "type", at), at))
                    .setX(TraceJson.exact(b, "x", at)).setY(TraceJson.exact(b, "y", at))
                    .setAngle(TraceJson.exact(b, "angle", at)).setVx(TraceJson.exact(b, "vx", at))
                    .setVy(TraceJson.exact(b, "vy", at)).setAngularVelocity(TraceJson.exact(b, "angularVelocity", at)));
        }
        return state.build().toByteArray();
    }

    private static int type(String name, String where) {
        try {
            return spacetow.trace.proto.BodyType.valueOf(name.toUpperCase(Locale.ROOT)).getNumber();
        } catch (IllegalArgumentException e) {
            throw new TraceFormatException(where + ".type must be static, dynamic or kinematic but was '" + name + "'", e);
        }
    }

    /** Fields after update and kind, each with its sibling {@code Bits} field folded in. */
    private static byte[] event(JsonNode node, String where) {
        Event.Builder event = Event.newBuilder().setUpdate(TraceJson.integer(node, "update", where))
                .setKind(TraceJson.text(node, "kind", where));
        for (Iterator<Map.Entry<String, JsonNode>> it = node.fields(); it.hasNext();) {
            Map.Entry<String, JsonNode> entry = it.next();
            String name = entry.getKey();
            JsonNode value = entry.getValue();
            if (name.equals("update") || name.equals("kind") || name.endsWith("Bits") && node.has(stem(name))) {
                continue;
            }
            EventField.Builder field = EventField.newBuilder().setName(name);
            if (node.has(name + "Bits")) {
                field.setNumber(TraceJson.exact(node, name, where));
            } else if (value.isObject()) {
                field.setPoint(point(value, where + "." + name));
            } else if (value.isIntegralNumber()) {
                field.setInteger(value.asLong());
            } else if (value.isBoolean()) {
                field.setFlag(value.asBoolean());
            } else if (value.isTextual()) {
                field.setText(value.asText());
            } else {
                throw new TraceFormatException(where + "." + name + " must be a number with bits, a point, an integer,"
                        + " a boolean or a string but was " + value);
            }
            event.addFields(field);
        }
        return event.build().toByteArray();
    }

    private static String stem(String bitsName) {
        return bitsName.substring(0, bitsName.length() - "Bits".length());
    }

    private static Point point(JsonNode node, String where) {
        return EventProto.point(new Vec2(TraceJson.exact(node, "x", where), TraceJson.exact(node, "y", where)));
    }

    private static byte[] scene(JsonNode node, String where) {
        Scene.Builder scene = Scene.newBuilder().setKind(TraceJson.text(node, "kind", where))
                .setId(TraceJson.text(node, "id", where)).setSourceFile(TraceJson.text(node, "sourceFile", where))
                .setSourceSha256(TraceJson.text(node, "sourceSha256", where));
        int i = 0;
        for (JsonNode b : TraceJson.child(node, "bodies", where)) {
            String at = where + ".bodies[" + i++ + "]";
            SceneBody.Builder body = SceneBody.newBuilder().setId((int) TraceJson.integer(b, "id", at))
                    .setRole(TraceJson.text(b, "role", at)).setTypeValue(type(TraceJson.text(b, "type", at), at))
                    .setX(TraceJson.exact(b, "x", at)).setY(TraceJson.exact(b, "y", at))
                    .setAngle(TraceJson.exact(b, "angle", at));
            shape(body, TraceJson.child(b, "shape", at), at + ".shape");
            scene.addBodies(body);
        }
        return scene.build().toByteArray();
    }

    private static void shape(SceneBody.Builder body, JsonNode shape, String at) {
        String kind = TraceJson.text(shape, "kind", at);
        switch (kind) {
            case "circle" -> body.setCircle(Circle.newBuilder().setCenter(point(TraceJson.child(shape, "center", at), at))
                    .setRadius(TraceJson.exact(shape, "radius", at)));
            case "edge" -> body.setEdge(Edge.newBuilder().setStart(point(TraceJson.child(shape, "start", at), at))
                    .setEnd(point(TraceJson.child(shape, "end", at), at)).setDepth(TraceJson.exact(shape, "depth", at)));
            case "line" -> body.setLine(Line.newBuilder().setStart(point(TraceJson.child(shape, "start", at), at))
                    .setEnd(point(TraceJson.child(shape, "end", at), at)));
            case "polygon" -> {
                Polygon.Builder polygon = Polygon.newBuilder();
                for (JsonNode v : TraceJson.child(shape, "vertices", at)) {
                    polygon.addVertices(point(v, at + ".vertices"));
                }
                body.setPolygon(polygon);
            }
            default -> throw new TraceFormatException(at + ".kind must be circle, edge, line or polygon but was '"
                    + kind + "'");
        }
    }

    private static byte[] keyframe(JsonNode node, String where) {
        Keyframe.Builder keyframe = Keyframe.newBuilder().setUpdate(TraceJson.integer(node, "update", where))
                .setHash(DoubleBits.parse64(TraceJson.text(node, "hash", where), where + ".hash"))
                .setWorld(KeyframeWorldProto.fromJson(TraceJson.child(node, "world", where), where + ".world"));
        JsonNode session = node.get("session");
        if (session != null && !session.isNull()) {
            keyframe.setSession(KeyframeSessionProto.fromJson(session, where + ".session"));
        }
        return keyframe.build().toByteArray();
    }
}
