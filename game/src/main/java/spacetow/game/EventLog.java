package spacetow.game;

import java.util.ArrayList;
import java.util.List;

/** A session's events: all of them since the session began (or resumed), and those of the current update. */
final class EventLog {
    private final List<GameEvent> all = new ArrayList<>();
    private final List<GameEvent> thisUpdate = new ArrayList<>();

    /** Starts a new update: its events so far are none. */
    void beginUpdate() {
        thisUpdate.clear();
    }

    void add(GameEvent event) {
        all.add(event);
        thisUpdate.add(event);
    }

    /** The events of the current update, in the order they happened. */
    List<GameEvent> thisUpdate() {
        return List.copyOf(thisUpdate);
    }

    /** Every event, in order. */
    List<GameEvent> all() {
        return List.copyOf(all);
    }

    int size() {
        return all.size();
    }

    /** Forgets every event after the first {@code count} (a restore goes back to before them). */
    void truncate(int count) {
        all.subList(count, all.size()).clear();
    }
}
