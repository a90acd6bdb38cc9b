package spacetow.level;

import crappy.math.Rot;
import crappy.math.Vec2;
import java.util.ArrayList;
import java.util.List;
import spacetow.input.Echo;

/**
 * Reads one shape of a scene or level file ({@code docs/scene-format.md#shape}): a circle, edge,
 * line, polygon or box, or in walls a chain of edges. Every shape is checked here as the engine
 * will build it (a box's corners distinct in double precision, a polygon convex), so that building
 * it cannot fail.
 */
final class ShapeReader {
    private ShapeReader() {
    }

    /** One shape of a body (no chains). */
    static ShapeDef one(Fields f) {
        String kind = f.string("kind");
        ShapeDef shape = single(f, kind, false);
        f.finish();
        return shape;
    }

    /**
     * One shape, or for a {@code chain} (allowed in walls only) the edges it stands for. Reads
     * {@code kind} first so that the fields expected in the message are the ones of that kind.
     */
    static List<ShapeDef> shape(Fields f, boolean allowChain) {
        String kind = f.string("kind");
        List<ShapeDef> shapes = allowChain && kind.equals("chain") ? chain(f) : List.of(single(f, kind, allowChain));
        f.finish();
        return shapes;
    }

    /** A shape that is not a chain, of kind {@code kind}; a chain is refused (as out of place or unknown). */
    private static ShapeDef single(Fields f, String kind, boolean allowChain) {
        return switch (kind) {
            case "circle" -> new ShapeDef.Circle(f.vec("center", Vec2.ZERO), f.number("radius", Bound.positive()));
            case "edge" -> {
                Vec2[] ends = ends(f);
                yield new ShapeDef.Edge(ends[0], ends[1], f.number("depth", 0.0, Bound.nonNegative()));
            }
            case "line" -> {
                Vec2[] ends = ends(f);
                yield new ShapeDef.Line(ends[0], ends[1]);
            }
            case "polygon" -> polygon(f, f.list("vertices", true, Fields.Element::vec));
            case "box" -> box(f);
            case "chain" -> throw f.fail("kind", f.pathOf("kind") + " 'chain' is only allowed in game.walls.shapes,"
                    + " expected circle, edge, line, polygon or box");
            default -> throw f.fail("kind", f.pathOf("kind") + " must be one of circle, edge, line, polygon, box"
                    + (allowChain ? ", chain" : "") + " but was " + Echo.quote(kind));
        };
    }

    /** The {@code start} and {@code end} of a segment, which must differ. */
    static Vec2[] ends(Fields f) {
        Vec2 start = f.vec("start");
        Vec2 end = f.vec("end");
        if (start.distance(end) <= 1e-9) {
            throw f.fail("end", f.pathOf("end") + " must differ from start " + show(start)
                    + ", expected a segment of non-zero length");
        }
        return new Vec2[] {start, end};
    }

    /** A point as messages write it. */
    static String show(Vec2 v) {
        return "[" + v.x() + ", " + v.y() + "]";
    }

    private static ShapeDef.Polygon polygon(Fields f, List<Vec2> vertices) {
        String problem = PolygonCheck.problem(vertices);
        if (problem != null) {
            throw f.fail("vertices", f.pathOf("vertices") + " " + problem);
        }
        return new ShapeDef.Polygon(vertices);
    }

    private static ShapeDef.Polygon box(Fields f) {
        double hw = f.number("halfWidth", Bound.positive());
        double hh = f.number("halfHeight", Bound.positive());
        Vec2 center = f.vec("center", Vec2.ZERO);
        Rot rot = Rot.of(f.number("angle", 0.0));
        List<Vec2> corners = new ArrayList<>();
        for (Vec2 c : List.of(new Vec2(-hw, -hh), new Vec2(hw, -hh), new Vec2(hw, hh), new Vec2(-hw, hh))) {
            corners.add(rot.apply(c).plus(center));
        }
        // Far from the origin a small box's corners round to the same doubles: say so here, where
        // the file can be pointed at, rather than let the engine refuse the polygon.
        String problem = PolygonCheck.problem(corners);
        if (problem != null) {
            throw f.fail("halfWidth", f.pathOf("halfWidth") + " " + hw + " and halfHeight " + hh + " at center "
                    + show(center) + " give a box that " + problem + " in double precision, expected a box whose"
                    + " corners stay distinct");
        }
        return new ShapeDef.Polygon(corners);
    }

    /** A polyline of one-way edges; each edge faces left of its direction, so go anticlockwise round a cave. */
    private static List<ShapeDef> chain(Fields f) {
        List<Vec2> points = f.list("points", true, Fields.Element::vec);
        boolean closed = f.bool("closed", false);
        double depth = f.number("depth", 0.0, Bound.nonNegative());
        if (points.size() < 2) {
            throw f.fail("points", f.pathOf("points") + " has " + points.size() + " points, needs at least 2");
        }
        List<ShapeDef> edges = new ArrayList<>();
        int count = closed ? points.size() : points.size() - 1;
        for (int i = 0; i < count; i++) {
            Vec2 a = points.get(i);
            Vec2 b = points.get((i + 1) % points.size());
            if (a.distance(b) <= 1e-9) {
                throw f.fail("points", f.pathOf("points") + " has coincident points " + i + " and "
                        + ((i + 1) % points.size()) + ", expected each edge to have non-zero length");
            }
            edges.add(new ShapeDef.Edge(a, b, depth));
        }
        return edges;
    }
}
