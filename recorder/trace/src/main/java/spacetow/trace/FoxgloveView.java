package spacetow.trace;

import com.fasterxml.jackson.core.JsonGenerator;
import crappy.dynamics.BodyType;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.BodySnapshot;
import crappy.world.ConnectorSnapshot;
import crappy.world.WorldSnapshot;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.TreeSet;
import spacetow.game.GameEvent;

/**
 * The optional Foxglove channels: {@code /foxglove/scene} ({@code foxglove.SceneUpdate}: static
 * bodies as line strips once, moving bodies as outlines at their pose on every recorded update,
 * deletions for bodies that left the world) and {@code /foxglove/log} ({@code foxglove.Log}, one
 * per game event). Only for viewing: replays never read them. Trigonometry goes through
 * {@link DMath}, so these bytes are as reproducible as the rest of the file.
 */
final class FoxgloveView {
    private static final int CIRCLE_SEGMENTS = 24;
    private static final int LINE_STRIP = 0;
    private static final int LINE_LOOP = 1;
    private static final int LINE_LIST = 2;
    private static final int INFO = 2;
    private static final int WARNING = 3;

    /** Ids of moving bodies drawn by the last update, to delete the ones that went away. */
    private TreeSet<Integer> shown = new TreeSet<>();

    /** The level: every static body as line strips in world coordinates, one entity. */
    static void writeStatic(JsonGenerator g, long logTime, List<BodySnapshot> bodies) throws IOException {
        g.writeStartObject();
        g.writeArrayFieldStart("deletions");
        g.writeEndArray();
        g.writeArrayFieldStart("entities");
        List<BodySnapshot> statics = new ArrayList<>();
        for (BodySnapshot b : bodies) {
            if (b.type() == BodyType.STATIC) {
                statics.add(b);
            }
        }
        entity(g, logTime, "level", "level", statics, 0.6f, 0.6f, 0.7f);
        g.writeEndArray();
        g.writeEndObject();
    }

    /** Moving bodies at their poses; deletions for moving bodies shown before and gone now. */
    void writeMoving(JsonGenerator g, long logTime, WorldSnapshot snapshot, Simulation simulation)
            throws IOException {
        List<BodySnapshot> bodies = snapshot.bodies();
        TreeSet<Integer> now = new TreeSet<>();
        for (BodySnapshot b : bodies) {
            if (b.type() != BodyType.STATIC) {
                now.add(b.id());
            }
        }
        g.writeStartObject();
        g.writeArrayFieldStart("deletions");
        for (int id : shown) {
            if (!now.contains(id)) {
                g.writeStartObject();
                time(g, "timestamp", logTime);
                g.writeNumberField("type", 0);
                g.writeStringField("id", "body " + id);
                g.writeEndObject();
            }
        }
        g.writeEndArray();
        g.writeArrayFieldStart("entities");
        for (BodySnapshot b : bodies) {
            if (b.type() != BodyType.STATIC) {
                entity(g, logTime, "body " + b.id(), simulation.role(b.id(), b.tags()), List.of(b), 1.0f, 0.8f, 0.2f);
            }
        }
        connectors(g, logTime, snapshot.connectors());
        g.writeEndArray();
        g.writeEndObject();
        shown = now;
    }

    /** Every connector (the tow rope) as a segment between its world anchors: one entity, replaced each time. */
    private static void connectors(JsonGenerator g, long logTime, List<ConnectorSnapshot> connectors)
            throws IOException {
        entityStart(g, logTime, "connectors", "connectors");
        g.writeArrayFieldStart("lines");
        g.writeStartObject();
        g.writeNumberField("type", LINE_LIST);
        pose(g, 0.0, 0.0, 0.0);
        g.writeNumberField("thickness", 0.02);
        g.writeBooleanField("scale_invariant", false);
        g.writeArrayFieldStart("points");
        for (ConnectorSnapshot c : connectors) {
            point(g, c.anchorAx(), c.anchorAy());
            point(g, c.anchorBx(), c.anchorBy());
        }
        g.writeEndArray();
        color(g, 0.3f, 0.9f, 1.0f);
        g.writeArrayFieldStart("colors");
        g.writeEndArray();
        g.writeArrayFieldStart("indices");
        g.writeEndArray();
        g.writeEndObject();
        g.writeEndArray();
        entityEnd(g);
    }

    /** One game event as a foxglove.Log; crashes and broken ropes are warnings. */
    static void writeLog(JsonGenerator g, long logTime, long update, GameEvent event) throws IOException {
        String kind = event.kind();
        g.writeStartObject();
        time(g, "timestamp", logTime);
        g.writeNumberField("level", kind.equals("crash") || kind.equals("tow_broken") ? WARNING : INFO);
        g.writeStringField("message", "update " + update + ": " + EventJson.describe(event));
        g.writeStringField("name", "spacetow");
        g.writeStringField("file", "");
        g.writeNumberField("line", 0);
        g.writeEndObject();
    }

    private static void entity(JsonGenerator g, long logTime, String id, String role, List<BodySnapshot> bodies,
            float r, float gr, float b) throws IOException {
        entityStart(g, logTime, id, role);
        g.writeArrayFieldStart("lines");
        for (BodySnapshot body : bodies) {
            line(g, body, r, gr, b);
        }
        g.writeEndArray();
        entityEnd(g);
    }

    /** The fields of a SceneEntity before its lines, with every other primitive list empty. */
    private static void entityStart(JsonGenerator g, long logTime, String id, String role) throws IOException {
        g.writeStartObject();
        time(g, "timestamp", logTime);
        g.writeStringField("frame_id", "world");
        g.writeStringField("id", id);
        g.writeObjectFieldStart("lifetime");
        g.writeNumberField("sec", 0);
        g.writeNumberField("nsec", 0);
        g.writeEndObject();
        g.writeBooleanField("frame_locked", false);
        g.writeArrayFieldStart("metadata");
        g.writeStartObject();
        g.writeStringField("key", "role");
        g.writeStringField("value", role);
        g.writeEndObject();
        g.writeEndArray();
        for (String empty : List.of("arrows", "cubes", "spheres", "cylinders")) {
            g.writeArrayFieldStart(empty);
            g.writeEndArray();
        }
    }

    /** The fields of a SceneEntity after its lines. */
    private static void entityEnd(JsonGenerator g) throws IOException {
        for (String empty : List.of("triangles", "texts", "models")) {
            g.writeArrayFieldStart(empty);
            g.writeEndArray();
        }
        g.writeEndObject();
    }

    /** The body's outline in its own frame, placed by a pose (rotation about z by the body's angle). */
    private static void line(JsonGenerator g, BodySnapshot body, float r, float gr, float b) throws IOException {
        Shape shape = body.shape();
        boolean closed = shape instanceof PolygonShape || shape instanceof CircleShape;
        g.writeStartObject();
        g.writeNumberField("type", closed ? LINE_LOOP : LINE_STRIP);
        pose(g, body.x(), body.y(), body.angle());
        g.writeNumberField("thickness", 0.03);
        g.writeBooleanField("scale_invariant", false);
        g.writeArrayFieldStart("points");
        for (Vec2 p : outline(shape)) {
            point(g, p.x(), p.y());
        }
        g.writeEndArray();
        color(g, r, gr, b);
        g.writeArrayFieldStart("colors");
        g.writeEndArray();
        g.writeArrayFieldStart("indices");
        g.writeEndArray();
        g.writeEndObject();
    }

    /** A pose in the plane: position (x, y, 0), rotation by {@code angle} about z as a quaternion. */
    private static void pose(JsonGenerator g, double x, double y, double angle) throws IOException {
        g.writeObjectFieldStart("pose");
        g.writeObjectFieldStart("position");
        g.writeNumberField("x", x);
        g.writeNumberField("y", y);
        g.writeNumberField("z", 0.0);
        g.writeEndObject();
        g.writeObjectFieldStart("orientation");
        g.writeNumberField("x", 0.0);
        g.writeNumberField("y", 0.0);
        g.writeNumberField("z", DMath.sin(angle * 0.5));
        g.writeNumberField("w", DMath.cos(angle * 0.5));
        g.writeEndObject();
        g.writeEndObject();
    }

    private static void point(JsonGenerator g, double x, double y) throws IOException {
        g.writeStartObject();
        g.writeNumberField("x", x);
        g.writeNumberField("y", y);
        g.writeNumberField("z", 0.0);
        g.writeEndObject();
    }

    private static void color(JsonGenerator g, float r, float gr, float b) throws IOException {
        g.writeObjectFieldStart("color");
        g.writeNumberField("r", r);
        g.writeNumberField("g", gr);
        g.writeNumberField("b", b);
        g.writeNumberField("a", 1.0f);
        g.writeEndObject();
    }

    static List<Vec2> outline(Shape shape) {
        if (shape instanceof PolygonShape p) {
            return p.vertices();
        }
        if (shape instanceof CircleShape c) {
            List<Vec2> points = new ArrayList<>(CIRCLE_SEGMENTS);
            for (int i = 0; i < CIRCLE_SEGMENTS; i++) {
                double a = DMath.TWO_PI * i / CIRCLE_SEGMENTS;
                points.add(new Vec2(c.center().x() + c.radius() * DMath.cos(a), c.center().y() + c.radius() * DMath.sin(a)));
            }
            return points;
        }
        if (shape instanceof EdgeShape e) {
            return List.of(e.start(), e.end());
        }
        LineShape l = (LineShape) shape;
        return List.of(l.start(), l.end());
    }

    private static void time(JsonGenerator g, String name, long logTime) throws IOException {
        g.writeObjectFieldStart(name);
        g.writeNumberField("sec", logTime / 1_000_000_000L);
        g.writeNumberField("nsec", logTime % 1_000_000_000L);
        g.writeEndObject();
    }
}
