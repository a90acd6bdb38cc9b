package spacetow.trace;

import crappy.math.Vec2;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import spacetow.game.EventWriter;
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

    /**
     * Encodes the event into {@code into}'s buffer (cleared first), field by field as the generated
     * {@code Event} would serialise it: the oneof's value is present even when zero or empty, a
     * point's coordinates follow implicit presence. Allocates nothing for the ASCII names and
     * constants every event has.
     */
    static void encode(long update, GameEvent event, Encoder into) {
        into.out.clear();
        into.out.uint64(Event.UPDATE_FIELD_NUMBER, update);
        into.out.utf8(Event.KIND_FIELD_NUMBER, into.utf8(event.kind()));
        try {
            event.writeFields(into);
        } catch (IOException e) {
            throw new UncheckedIOException("an event is encoded in memory and cannot fail", e);
        }
    }

    /**
     * Writes an event's fields into {@code out} as {@code EventField} messages; kept by the writer
     * and reused. Kinds and field names are the events' constants, so each is encoded to UTF-8 once
     * and kept in {@code names} (by value, so the map grows only with the distinct names there are;
     * never iterated): encoding them char by char for every event cost more than the rest of it.
     * In front of the map, a small table by the name's hash holds the last name seen in each slot
     * and its bytes, asked by reference: the same constant string is then found without the map's
     * hashing and comparing, which cost as much as the rest of the event again.
     */
    record Encoder(ProtoBuffer out, Map<String, byte[]> names, String[] recentNames, byte[][] recentBytes)
            implements EventWriter {
        /** Slots of the table in front of the map (a power of two). */
        private static final int RECENT = 64;

        Encoder(ProtoBuffer out) {
            this(out, new HashMap<>(), new String[RECENT], new byte[RECENT][]);
        }

        /** The UTF-8 bytes of a kind or a field name, as {@link ProtoBuffer#string} would write them. */
        byte[] utf8(String name) {
            int slot = name.hashCode() & (RECENT - 1);
            if (recentNames[slot] == name) {
                return recentBytes[slot];
            }
            byte[] bytes = names.computeIfAbsent(name, n -> n.getBytes(StandardCharsets.UTF_8));
            recentNames[slot] = name;
            recentBytes[slot] = bytes;
            return bytes;
        }

        @Override
        public void text(String name, String value) {
            int mark = begin(name);
            out.stringPresent(EventField.TEXT_FIELD_NUMBER, String.valueOf(value));
            out.endMessage(mark);
        }

        @Override
        public void integer(String name, long value) {
            int mark = begin(name);
            out.sint64Present(EventField.INTEGER_FIELD_NUMBER, value);
            out.endMessage(mark);
        }

        @Override
        public void number(String name, double value) {
            int mark = begin(name);
            out.dblPresent(EventField.NUMBER_FIELD_NUMBER, value);
            out.endMessage(mark);
        }

        @Override
        public void point(String name, Vec2 value) {
            int mark = begin(name);
            int point = out.beginMessage(EventField.POINT_FIELD_NUMBER);
            out.dbl(Point.X_FIELD_NUMBER, value.x());
            out.dbl(Point.Y_FIELD_NUMBER, value.y());
            out.endMessage(point);
            out.endMessage(mark);
        }

        @Override
        public void constant(String name, Enum<?> value) {
            int mark = begin(name);
            out.utf8Present(EventField.TEXT_FIELD_NUMBER, LowercaseNames.of(value));
            out.endMessage(mark);
        }

        private int begin(String name) {
            int mark = out.beginMessage(Event.FIELDS_FIELD_NUMBER);
            out.utf8(EventField.NAME_FIELD_NUMBER, utf8(name));
            return mark;
        }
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
