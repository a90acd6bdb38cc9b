package crappy.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.math.Vec2;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.function.Executable;

/** Degenerate and non-finite shapes are rejected with a message naming the field and the value. */
class ShapeValidationTest {
    private static void rejects(Executable e, String... fragments) {
        IllegalArgumentException ex = assertThrows(IllegalArgumentException.class, e);
        for (String f : fragments) {
            assertTrue(ex.getMessage().contains(f), () -> "message '" + ex.getMessage() + "' lacks '" + f + "'");
        }
    }

    @Test
    void circleRejectsBadRadiusAndCenter() {
        rejects(() -> CircleShape.of(-0.5), "circle radius", "-0.5");
        rejects(() -> CircleShape.of(0.0), "circle radius", "0.0");
        rejects(() -> CircleShape.of(Double.NaN), "circle radius", "NaN");
        rejects(() -> CircleShape.of(Double.POSITIVE_INFINITY), "circle radius", "Infinity");
        rejects(() -> new CircleShape(new Vec2(Double.NaN, 0), 1), "circle center", "NaN");
        rejects(() -> new CircleShape(null, 1), "circle center", "null");
    }

    @Test
    void edgeAndLineRejectDegenerateSegments() {
        rejects(() -> new EdgeShape(new Vec2(1, 1), new Vec2(1, 1), 0), "edge start", "edge end", "x=1.0, y=1.0");
        rejects(() -> new EdgeShape(new Vec2(0, 0), new Vec2(1, 1), -2), "edge depth", "-2.0");
        rejects(() -> new EdgeShape(new Vec2(0, 0), new Vec2(1, 1), Double.NaN), "edge depth", "NaN");
        rejects(() -> new EdgeShape(new Vec2(0, Double.NEGATIVE_INFINITY), new Vec2(1, 1), 0), "edge start", "Infinity");
        rejects(() -> new LineShape(new Vec2(2, 3), new Vec2(2, 3)), "line start", "line end");
        rejects(() -> new LineShape(new Vec2(2, 3), new Vec2(Double.NaN, 3)), "line end", "NaN");
    }

    @Test
    void polygonRejectsTooFewAndNonFiniteVertices() {
        rejects(() -> PolygonShape.of(List.of(new Vec2(0, 0), new Vec2(1, 0))), "at least 3", "2");
        rejects(() -> PolygonShape.of(null), "at least 3", "null");
        rejects(() -> PolygonShape.of(List.of(new Vec2(0, 0), new Vec2(1, Double.NaN), new Vec2(0, 1))),
                "vertices[1]", "NaN");
    }

    @Test
    void polygonRejectsCoincidentAndCollinearVertices() {
        rejects(() -> PolygonShape.of(List.of(new Vec2(0, 0), new Vec2(1, 0), new Vec2(1, 1), new Vec2(1, 0))),
                "vertices[1]", "vertices[3]", "must differ");
        rejects(() -> PolygonShape.of(List.of(new Vec2(0, 0), new Vec2(1, 0), new Vec2(2, 0))), "area", "0");
        rejects(() -> PolygonShape.of(List.of(new Vec2(0, 0), new Vec2(1, 0), new Vec2(2, 0), new Vec2(1, 1))),
                "vertices[1]", "collinear");
    }

    @Test
    void polygonRejectsConcaveAndSelfIntersectingOutlines() {
        // an arrowhead: vertex 2 points inwards
        rejects(() -> PolygonShape.of(List.of(new Vec2(0, 0), new Vec2(2, 0), new Vec2(1, 0.5), new Vec2(1, 2))),
                "convex", "vertices[");
        // a pentagram turns the same way at every vertex yet is not convex
        List<Vec2> star = new java.util.ArrayList<>();
        for (int i = 0; i < 5; i++) {
            star.add(Vec2.fromAngle(i * 4 * crappy.math.DMath.PI / 5));
        }
        rejects(() -> PolygonShape.of(star), "convex");
    }

    @Test
    void boxRejectsBadExtents() {
        rejects(() -> PolygonShape.box(-1, 1), "box halfWidth", "-1.0");
        rejects(() -> PolygonShape.box(1, 0), "box halfHeight", "0.0");
        rejects(() -> PolygonShape.box(1, 1, Vec2.ZERO, Double.NaN), "box angle", "NaN");
    }

    @Test
    void massRejectsNegativeOrNonFiniteDensity() {
        rejects(() -> CircleShape.of(1).massProperties(-1), "density", "-1.0");
        rejects(() -> PolygonShape.box(1, 1).massProperties(Double.NaN), "density", "NaN");
        rejects(() -> new LineShape(Vec2.ZERO, Vec2.UNIT_X).massProperties(Double.POSITIVE_INFINITY), "density");
    }

    @Test
    void validPolygonKeepsItsVertexCount() {
        assertEquals(4, PolygonShape.box(1, 2).vertexCount());
    }
}
