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
    /**
     * The last decimal written for each of a few field names (matched by identity: the events'
     * names are constants), with the bits it was written from.
     */
    private final String[] numberNames = new String[4];
    private final long[] numberBits = new long[4];
    private final StringBuilder[] decimals = {new StringBuilder(), new StringBuilder(), new StringBuilder(),
        new StringBuilder()};
    private int nextSlot;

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

    /**
     * The number's shortest decimal, copied from the last one written for the same field name when
     * its bits are the same (fuel_used's impulse is one constant on every event; its total is not).
     */
    @Override
    public void number(String name, double value) {
        field(name);
        long bits = Double.doubleToRawLongBits(value);
        int slot = slot(name);
        StringBuilder decimal = decimals[slot];
        if (numberNames[slot] == name && numberBits[slot] == bits) {
            text.append(decimal);
            return;
        }
        int start = text.length();
        ShortestDecimal.append(text, value);
        decimal.setLength(0);
        decimal.append(text, start, text.length());
        numberNames[slot] = name;
        numberBits[slot] = bits;
    }

    /** The cache slot of a number's field name: the one it had, else the next in turn. */
    private int slot(String name) {
        for (int i = 0; i < numberNames.length; i++) {
            if (numberNames[i] == name) {
                return i;
            }
        }
        int slot = nextSlot;
        nextSlot = (nextSlot + 1) % numberNames.length;
        return slot;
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
