package spacetow.game;

import crappy.math.Vec2;
import java.io.IOException;

/**
 * Where a {@link GameEvent} writes its own fields, one call per field in the event's declaration
 * order, so a serialiser (the trace's {@code /events} JSON, a log line) needs no reflection and
 * writes the same fields in the same order on every run. Each field's type is the call's.
 */
public interface EventWriter {
    void text(String name, String value) throws IOException;

    void integer(String name, long value) throws IOException;

    void number(String name, double value) throws IOException;

    void point(String name, Vec2 value) throws IOException;

    /** An enumeration constant ({@link Role}, {@link Layer}, {@link TowBreak}). */
    void constant(String name, Enum<?> value) throws IOException;
}
