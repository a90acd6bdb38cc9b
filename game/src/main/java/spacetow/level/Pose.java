package spacetow.level;

import crappy.math.Vec2;

/** Where a body starts: its origin in world coordinates and its angle (radians, anticlockwise). */
public record Pose(Vec2 position, double angle) {
}
