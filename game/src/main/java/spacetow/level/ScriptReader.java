package spacetow.level;

import crappy.dynamics.KinematicScript;
import crappy.math.Vec2;
import java.util.List;

/**
 * Reads a kinematic body's {@code script} ({@code docs/scene-format.md#script}), checked against
 * the engine's bounds so that building the engine's {@link KinematicScript} cannot fail.
 */
final class ScriptReader {
    private ScriptReader() {
    }

    /** A kinematic body's {@code script}: exactly one of {@code velocities} and {@code waypoints}. */
    static ScriptDef script(Fields f) {
        boolean velocities = f.has("velocities");
        boolean waypoints = f.has("waypoints");
        if (velocities == waypoints) {
            throw f.fail(f.path() + " must give exactly one of velocities and waypoints but gave "
                    + (velocities ? "both" : "neither"));
        }
        ScriptDef script;
        if (velocities) {
            script = new ScriptDef(nonEmpty(f, "velocities", f.list("velocities", true, e -> segment(e.object()))), List.of());
        } else {
            double[] previous = {0.0};
            List<KinematicScript.Waypoint> points = nonEmpty(f, "waypoints",
                    f.list("waypoints", true, e -> waypoint(e.object(), previous)));
            script = new ScriptDef(List.of(), points);
        }
        f.finish();
        return script;
    }

    private static <T> List<T> nonEmpty(Fields f, String field, List<T> items) {
        if (items.isEmpty()) {
            throw f.fail(field, f.pathOf(field) + " is empty, expected at least one entry");
        }
        return items;
    }

    private static KinematicScript.Segment segment(Fields f) {
        double duration = f.number("duration", Bound.positive());
        Vec2 v = f.vec("velocity", Vec2.ZERO);
        double w = f.number("angularVelocity", 0.0);
        f.finish();
        return new KinematicScript.Segment(duration, v.x(), v.y(), w);
    }

    /** One waypoint, whose time must come after {@code previous[0]} (the waypoint before, or time 0). */
    private static KinematicScript.Waypoint waypoint(Fields f, double[] previous) {
        double time = f.number("time", Bound.positive());
        if (!(time > previous[0])) {
            throw f.fail("time", f.pathOf("time") + " must be after " + previous[0] + " (the waypoint before) but was "
                    + time);
        }
        previous[0] = time;
        Vec2 p = f.vec("position");
        double angle = f.number("angle", 0.0);
        f.finish();
        return new KinematicScript.Waypoint(time, p.x(), p.y(), angle);
    }
}
