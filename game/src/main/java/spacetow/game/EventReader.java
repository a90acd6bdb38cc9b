package spacetow.game;

import crappy.math.Vec2;

/**
 * Where {@link GameEvent#read} takes an event's fields from, by name, each as the type the event
 * wrote it with ({@link EventWriter}). A missing or malformed field is the implementation's error
 * to raise, naming where it was read from.
 */
public interface EventReader {
    String text(String name);

    long integer(String name);

    double number(String name);

    Vec2 point(String name);

    <E extends Enum<E>> E constant(String name, Class<E> type);
}
