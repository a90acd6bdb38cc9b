package spacetow.level;

import crappy.math.Vec2;
import java.util.List;

/**
 * A collision shape as a scene file describes it, in the body's local coordinates. These mirror the
 * engine's shapes one to one; {@link SceneReader} has already checked them (positive radius,
 * distinct end points, convex polygons), so building the engine shape cannot fail.
 */
public sealed interface ShapeDef {
    /** The {@code "kind"} value in the file. */
    String kind();

    /** A solid disc. */
    record Circle(Vec2 center, double radius) implements ShapeDef {
        public String kind() {
            return "circle";
        }
    }

    /** A one-way wall whose solid side faces (end - start) rotated 90° anticlockwise. */
    record Edge(Vec2 start, Vec2 end, double depth) implements ShapeDef {
        public String kind() {
            return "edge";
        }
    }

    /** A two-way wall. */
    record Line(Vec2 start, Vec2 end) implements ShapeDef {
        public String kind() {
            return "line";
        }
    }

    /** A convex polygon; vertices in either winding (the engine stores them anticlockwise). */
    record Polygon(List<Vec2> vertices) implements ShapeDef {
        public Polygon {
            vertices = List.copyOf(vertices);
        }

        public String kind() {
            return "polygon";
        }
    }
}
