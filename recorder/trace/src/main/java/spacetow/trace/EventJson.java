package spacetow.trace;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.io.NumberOutput;
import crappy.math.Vec2;
import java.io.IOException;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.RecordComponent;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import spacetow.game.GameEvent;

/**
 * A game event as one {@code /events} message: the trace update it happened in, its kind, then
 * its record components in declaration order (a fixed order, so the bytes are stable). Doubles
 * are exact (with bits), points are {x, y} objects, enums are lowercase names. The event's own
 * 0-based frame index is not repeated: {@code update} is that index + 1, the update after which
 * the matching {@code /state} is taken.
 */
final class EventJson {
    private EventJson() {
    }

    static void write(JsonGenerator g, long update, Record event) throws IOException {
        write(g, update, kind(event), fields(event));
    }

    /**
     * The same object from its parts, as a format-2 trace carries them: values are Double, Long,
     * Vec2, Boolean or String (enumerations as their lowercase names), which write as the record
     * components they came from.
     */
    static void write(JsonGenerator g, long update, String kind, List<Field> fields) throws IOException {
        g.writeStartObject();
        g.writeNumberField("update", update);
        g.writeStringField("kind", kind);
        for (Field field : fields) {
            g.writeFieldName(field.name());
            writeValue(g, field.name(), field.value());
        }
        g.writeEndObject();
    }

    /** One field of an event: its name and its value as a Double, Long, Vec2, Boolean or String. */
    record Field(String name, Object value) {
    }

    /** The event's record components but {@code update}, in declaration order, as {@link Field}s. */
    static List<Field> fields(Record event) {
        List<Field> fields = new ArrayList<>();
        for (RecordComponent component : event.getClass().getRecordComponents()) {
            if (component.getName().equals("update")) {
                continue;
            }
            fields.add(new Field(component.getName(), normal(value(event, component))));
        }
        return fields;
    }

    private static Object normal(Object value) {
        if (value instanceof Integer || value instanceof Long) {
            return ((Number) value).longValue();
        }
        if (value instanceof Enum<?> e) {
            return e.name().toLowerCase(Locale.ROOT);
        }
        if (value instanceof Double || value instanceof Vec2 || value instanceof Boolean) {
            return value;
        }
        return String.valueOf(value);
    }

    /** "crash what=ship where=(1.5, 2.25) hit=walls": the event for a person (the Foxglove log). */
    static String describe(Record event) {
        StringBuilder sb = new StringBuilder(kind(event));
        for (RecordComponent component : event.getClass().getRecordComponents()) {
            if (component.getName().equals("update")) {
                continue;
            }
            sb.append(' ').append(component.getName()).append('=').append(text(value(event, component)));
        }
        return sb.toString();
    }

    static String kind(Record event) {
        return event instanceof GameEvent e ? e.kind() : event.getClass().getSimpleName();
    }

    private static Object value(Record event, RecordComponent component) {
        try {
            return component.getAccessor().invoke(event);
        } catch (IllegalAccessException | InvocationTargetException e) {
            throw new IllegalStateException("cannot read " + component.getName() + " of " + event, e);
        }
    }

    private static void writeValue(JsonGenerator g, String name, Object value) throws IOException {
        if (value instanceof Double d) {
            g.writeNumber(d);
            g.writeStringField(name + "Bits", DoubleBits.hex(d));
        } else if (value instanceof Long n) {
            g.writeNumber(n);
        } else if (value instanceof Vec2 v) {
            ShapeJson.vec(g, v);
        } else if (value instanceof Boolean b) {
            g.writeBoolean(b);
        } else {
            g.writeString((String) value);
        }
    }

    /** Numbers through Jackson's shortest-form writer: the same text on every JDK. */
    private static String text(Object value) {
        if (value instanceof Double d) {
            return NumberOutput.toString(d, true);
        }
        if (value instanceof Vec2 v) {
            return "(" + NumberOutput.toString(v.x(), true) + ", " + NumberOutput.toString(v.y(), true) + ")";
        }
        if (value instanceof Enum<?> e) {
            return e.name().toLowerCase(Locale.ROOT);
        }
        return String.valueOf(value);
    }
}
