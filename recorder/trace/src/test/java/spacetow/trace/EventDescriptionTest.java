package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.math.Vec2;
import java.util.List;
import org.junit.jupiter.api.Test;
import spacetow.game.GameEvent;

/**
 * A reused {@link EventDescription}, which copies a number's decimal from the last event when the
 * field and its bits are the same, describes every event as a fresh one does: a constant impulse
 * beside a changing total, the same value under another field name, -0.0 after 0.0.
 */
class EventDescriptionTest {
    @Test
    void reusedDescriptionWritesWhatAFreshOneWrites() {
        List<GameEvent> events = List.of(new GameEvent.FuelUsed(1, 0.0125, 0.0125),
                new GameEvent.FuelUsed(2, 0.0125, 0.025), new GameEvent.FuelUsed(3, 0.0125, 0.0375),
                new GameEvent.TowAttached(4, new Vec2(1.5, -2.0), new Vec2(0.0, 3.25), 0.0125),
                new GameEvent.FuelUsed(5, 0.0125, 0.05), new GameEvent.FuelUsed(6, 0.0, 0.05),
                new GameEvent.FuelUsed(7, -0.0, 0.05), new GameEvent.LevelComplete(8, "level1", 0.05),
                new GameEvent.FuelUsed(9, 0.0125, 0.0625));
        EventDescription reused = new EventDescription();
        for (GameEvent event : events) {
            reused.cleared();
            reused.append(event);
            assertEquals(EventJson.describe(event), reused.text().toString(), event.toString());
        }
    }
}
