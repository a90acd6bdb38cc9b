package spacetow.trace;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.io.NumberOutput;
import crappy.math.Vec2;
import java.io.IOException;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.RecordComponent;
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
        g.writeStartObject();
        g.writeNumberField("update", update);
        g.writeStringField("kind", kind(event));
        for (RecordComponent component : event.getClass().getRecordComponents()) {
            if (component.getName().equals("update")) {
                continue;
            }
            Object value = value(event, component);
            g.writeFieldName(component.getName());
            writeValue(g, component.getName(), value);
        }
        g.writeEndObject();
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
        } else if (value instanceof Integer || value instanceof Long) {
            g.writeNumber(((Number) value).longValue());
        } else if (value instanceof Vec2 v) {
            ShapeJson.vec(g, v);
        } else if (value instanceof Enum<?> e) {
            g.writeString(e.name().toLowerCase(Locale.ROOT));
        } else if (value instanceof Boolean b) {
            g.writeBoolean(b);
        } else {
            g.writeString(String.valueOf(value));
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
