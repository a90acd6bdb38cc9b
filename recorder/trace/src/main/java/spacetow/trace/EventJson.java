package spacetow.trace;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.databind.JsonNode;
import crappy.math.Vec2;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import spacetow.game.EventReader;
import spacetow.game.EventWriter;
import spacetow.game.GameEvent;

/**
 * A game event as one {@code /events} message and back: the trace update it happened in, its
 * kind, then its own fields as the event writes them ({@link GameEvent#writeFields}, declaration
 * order, so the bytes are stable). Doubles are exact (with bits), points are {x, y} objects, enums
 * are lowercase names. The event's own 0-based frame index is not repeated: {@code update} is
 * that index + 1, the update after which the matching {@code /state} is taken.
 */
final class EventJson {
    private EventJson() {
    }

    static void write(JsonGenerator g, long update, GameEvent event) throws IOException {
        g.writeStartObject();
        g.writeNumberField("update", update);
        g.writeStringField("kind", event.kind());
        event.writeFields(new Fields(g));
        g.writeEndObject();
    }

    /**
     * The same object from its parts, as a format-2 trace carries them: values are Double, Long,
     * Vec2, Boolean or String (constants as their lowercase names), written as {@link GameEvent#writeFields}
     * writes them, so the bytes are those of {@link #write(JsonGenerator, long, GameEvent)}.
     */
    static void write(JsonGenerator g, long update, String kind, List<Field> fields) throws IOException {
        g.writeStartObject();
        g.writeNumberField("update", update);
        g.writeStringField("kind", kind);
        Fields out = new Fields(g);
        for (Field field : fields) {
            Object value = field.value();
            if (value instanceof Double d) {
                out.number(field.name(), d);
            } else if (value instanceof Long n) {
                out.integer(field.name(), n);
            } else if (value instanceof Vec2 v) {
                out.point(field.name(), v);
            } else if (value instanceof Boolean b) {
                g.writeBooleanField(field.name(), b);
            } else {
                out.text(field.name(), (String) value);
            }
        }
        g.writeEndObject();
    }

    /** One field of an event: its name and its value as a Double, Long, Vec2, Boolean or String. */
    record Field(String name, Object value) {
    }

    /** The event's fields in the order it writes them, as {@link Field}s. */
    static List<Field> fields(GameEvent event) {
        Collected collected = new Collected();
        try {
            event.writeFields(collected);
        } catch (IOException e) {
            throw new UncheckedIOException("fields are collected in memory and cannot fail", e);
        }
        return collected.fields;
    }

    /**
     * The event an {@code /events} message describes, as {@link #write} wrote it; {@code where}
     * names the message in errors.
     */
    static GameEvent read(JsonNode message, String where) {
        int update = (int) TraceJson.integer(message, "update", where) - 1;
        String kind = TraceJson.text(message, "kind", where);
        try {
            return GameEvent.read(kind, update, new Values(message, where));
        } catch (IllegalArgumentException e) {
            throw new TraceFormatException(where + ".kind: " + e.getMessage(), e);
        }
    }

    /** "crash what=ship where=(1.5, 2.25) hit=walls": the event for a person (the Foxglove log; {@link EventDescription}). */
    static String describe(GameEvent event) {
        EventDescription description = new EventDescription();
        description.append(event);
        return description.text().toString();
    }

    private static String lowercase(Enum<?> value) {
        return value.name().toLowerCase(Locale.ROOT);
    }

    /** Fields as JSON: doubles with their bits, points as objects, constants by lowercase name. */
    private static final class Fields implements EventWriter {
        private final JsonGenerator g;

        Fields(JsonGenerator g) {
            this.g = g;
        }

        @Override
        public void text(String name, String value) throws IOException {
            g.writeStringField(name, String.valueOf(value));
        }

        @Override
        public void integer(String name, long value) throws IOException {
            g.writeNumberField(name, value);
        }

        @Override
        public void number(String name, double value) throws IOException {
            TraceJson.exact(g, name, value);
        }

        @Override
        public void point(String name, Vec2 value) throws IOException {
            g.writeFieldName(name);
            ShapeJson.vec(g, value);
        }

        @Override
        public void constant(String name, Enum<?> value) throws IOException {
            g.writeStringField(name, lowercase(value));
        }
    }

    /** Fields read back from a message: doubles from their bits. */
    private static final class Values implements EventReader {
        private final JsonNode message;
        private final String where;

        Values(JsonNode message, String where) {
            this.message = message;
            this.where = where;
        }

        @Override
        public String text(String name) {
            return TraceJson.text(message, name, where);
        }

        @Override
        public long integer(String name) {
            return TraceJson.integer(message, name, where);
        }

        @Override
        public double number(String name) {
            return TraceJson.exact(message, name, where);
        }

        @Override
        public Vec2 point(String name) {
            return TraceJson.point(TraceJson.child(message, name, where), where + "." + name);
        }

        @Override
        public <E extends Enum<E>> E constant(String name, Class<E> type) {
            return TraceJson.named(type, message, name, where);
        }
    }

    /** Fields as {@link Field}s: integers as Long, doubles as Double, points as Vec2, constants as lowercase names. */
    private static final class Collected implements EventWriter {
        private final List<Field> fields = new ArrayList<>();

        @Override
        public void text(String name, String value) {
            fields.add(new Field(name, String.valueOf(value)));
        }

        @Override
        public void integer(String name, long value) {
            fields.add(new Field(name, value));
        }

        @Override
        public void number(String name, double value) {
            fields.add(new Field(name, value));
        }

        @Override
        public void point(String name, Vec2 value) {
            fields.add(new Field(name, value));
        }

        @Override
        public void constant(String name, Enum<?> value) {
            fields.add(new Field(name, lowercase(value)));
        }
    }
}
