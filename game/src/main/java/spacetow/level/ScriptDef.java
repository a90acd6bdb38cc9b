package spacetow.level;

import crappy.dynamics.KinematicScript;
import java.util.List;

/**
 * A kinematic body's scripted motion as a file gives it: velocity segments or waypoints (exactly
 * one of the two lists is non-empty), from the body's position and angle at time 0.
 */
public record ScriptDef(List<KinematicScript.Segment> velocities, List<KinematicScript.Waypoint> waypoints) {
    public ScriptDef {
        velocities = List.copyOf(velocities);
        waypoints = List.copyOf(waypoints);
    }

    /** The engine's script, starting from pose (x, y, angle) at time 0. */
    public KinematicScript toEngine(double x, double y, double angle) {
        return waypoints.isEmpty() ? KinematicScript.ofVelocities(x, y, angle, velocities)
                : KinematicScript.ofWaypoints(x, y, angle, waypoints);
    }
}
