package spacetow.level;

import crappy.geometry.Aabb;
import java.util.List;

/**
 * Text shown to the player as they fly: the first time the ship's centre enters {@code region}
 * during a level, the lines are shown (the session reports it as an event with its update number).
 */
public record InterludeDef(String id, Aabb region, List<String> lines) {
    public InterludeDef {
        lines = List.copyOf(lines);
    }
}
