package spacetow.trace;

import com.fasterxml.jackson.core.JsonGenerator;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.Vec2;
import java.io.IOException;

/** An engine shape in body-local coordinates as the {@code /scene} message describes it. */
final class ShapeJson {
    private ShapeJson() {
    }

    static void write(JsonGenerator g, Shape shape) throws IOException {
        g.writeStartObject();
        g.writeStringField("kind", shape.kind());
        if (shape instanceof CircleShape c) {
            point(g, "center", c.center());
            TraceJson.exact(g, "radius", c.radius());
        } else if (shape instanceof EdgeShape e) {
            point(g, "start", e.start());
            point(g, "end", e.end());
            TraceJson.exact(g, "depth", e.depth());
        } else if (shape instanceof LineShape l) {
            point(g, "start", l.start());
            point(g, "end", l.end());
        } else if (shape instanceof PolygonShape p) {
            g.writeArrayFieldStart("vertices");
            for (Vec2 v : p.vertices()) {
                vec(g, v);
            }
            g.writeEndArray();
        }
        g.writeEndObject();
    }

    static void point(JsonGenerator g, String name, Vec2 v) throws IOException {
        g.writeFieldName(name);
        vec(g, v);
    }

    static void vec(JsonGenerator g, Vec2 v) throws IOException {
        g.writeStartObject();
        TraceJson.exact(g, "x", v.x());
        TraceJson.exact(g, "y", v.y());
        g.writeEndObject();
    }
}
