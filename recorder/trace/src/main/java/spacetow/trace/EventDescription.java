package spacetow.trace;

import crappy.math.Vec2;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.Locale;
import spacetow.game.EventWriter;
import spacetow.game.GameEvent;

/**
 * An event for a person, "crash what=ship where=(1.5, 2.25) hit=walls" (the Foxglove log), written
 * into one reused builder: integers and doubles appended in place (doubles as their shortest
 * decimal, {@link ShortestDecimal}), constants lower-cased character by character, so describing
 * an event allocates nothing and {@code /foxglove/log} costs only its message's bytes.
 */
final class EventDescription implements EventWriter {
    private final StringBuilder text = new StringBuilder();

    /** The builder, emptied: the caller may put text before the event's. */
    StringBuilder cleared() {
        text.setLength(0);
        return text;
    }

    /** The builder with everything appended so far. */
    StringBuilder text() {
        return text;
    }

    /** Appends the event's kind and fields. */
    void append(GameEvent event) {
        text.append(event.kind());
        try {
            event.writeFields(this);
        } catch (IOException e) {
            throw new UncheckedIOException("a description is built in memory and cannot fail", e);
        }
    }

    private StringBuilder field(String name) {
        return text.append(' ').append(name).append('=');
    }

    @Override
    public void text(String name, String value) {
        field(name).append(value);
    }

    @Override
    public void integer(String name, long value) {
        field(name).append(value);
    }

    @Override
    public void number(String name, double value) {
        ShortestDecimal.append(field(name), value);
    }

    @Override
    public void point(String name, Vec2 value) {
        ShortestDecimal.append(field(name).append('('), value.x());
        ShortestDecimal.append(text.append(", "), value.y());
        text.append(')');
    }

    /** The constant's name in lower case, as {@code toLowerCase(Locale.ROOT)} gives it (an ASCII name without a String). */
    @Override
    public void constant(String name, Enum<?> value) {
        field(name);
        String constant = value.name();
        int start = text.length();
        for (int i = 0, n = constant.length(); i < n; i++) {
            char c = constant.charAt(i);
            if (c >= 0x80) {
                text.setLength(start);
                text.append(constant.toLowerCase(Locale.ROOT));
                return;
            }
            text.append(c >= 'A' && c <= 'Z' ? (char) (c + ('a' - 'A')) : c);
        }
    }
}
