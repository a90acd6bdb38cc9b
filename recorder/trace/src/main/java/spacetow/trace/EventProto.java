package spacetow.trace;

import crappy.math.Vec2;
import java.util.ArrayList;
import java.util.List;
import spacetow.game.GameEvent;
import spacetow.trace.proto.Event;
import spacetow.trace.proto.EventField;
import spacetow.trace.proto.Point;

/**
 * A game event as a format-2 {@code /events} message ({@code spacetow.Event}): its kind and its
 * fields by name in declaration order, each with one typed value, doubles as doubles. Read back,
 * it gives the very {@link EventJson.Field}s it was written from, so a replay compares the events
 * of either format as the same JSON text.
 */
final class EventProto {
    private EventProto() {
    }

    static byte[] encode(long update, GameEvent event) {
        Event.Builder message = Event.newBuilder().setUpdate(update).setKind(event.kind());
        for (EventJson.Field field : EventJson.fields(event)) {
            EventField.Builder f = EventField.newBuilder().setName(field.name());
            Object value = field.value();
            if (value instanceof Double d) {
                f.setNumber(d);
            } else if (value instanceof Long n) {
                f.setInteger(n);
            } else if (value instanceof Vec2 v) {
                f.setPoint(point(v));
            } else if (value instanceof Boolean b) {
                f.setFlag(b);
            } else {
                f.setText((String) value);
            }
            message.addFields(f);
        }
        return message.build().toByteArray();
    }

    static Point point(Vec2 v) {
        return Point.newBuilder().setX(v.x()).setY(v.y()).build();
    }

    /** The fields of a decoded event; a field with no value set is a format error naming {@code where}. */
    static List<EventJson.Field> fields(Event event, String where) {
        List<EventJson.Field> fields = new ArrayList<>(event.getFieldsCount());
        for (EventField f : event.getFieldsList()) {
            Object value = switch (f.getValueCase()) {
                case NUMBER -> f.getNumber();
                case INTEGER -> f.getInteger();
                case POINT -> new Vec2(f.getPoint().getX(), f.getPoint().getY());
                case FLAG -> f.getFlag();
                case TEXT -> f.getText();
                case VALUE_NOT_SET -> throw new TraceFormatException(where + ": field '" + f.getName()
                        + "' has no value, expected one of number, integer, point, text, flag");
            };
            fields.add(new EventJson.Field(f.getName(), value));
        }
        return fields;
    }
}
