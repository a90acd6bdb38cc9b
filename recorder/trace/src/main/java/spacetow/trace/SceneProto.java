package spacetow.trace;

import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.Vec2;
import crappy.world.BodyStates;
import java.util.List;
import spacetow.trace.proto.Circle;
import spacetow.trace.proto.Edge;
import spacetow.trace.proto.Point;
import spacetow.trace.proto.Polygon;
import spacetow.trace.proto.Scene;
import spacetow.trace.proto.SceneBody;

/**
 * The {@code /scene} message, encoded by hand into a {@link ProtoBuffer} from the read-out of the
 * world's bodies, as the generated {@code Scene} would serialise it: fields in number order,
 * zeros and empty strings left out, and every sub-message the builders set present even when
 * empty (the shape of the oneof, a point at the origin). One pass over the bodies, each role
 * looked up once ({@link RoleBytes}), no builder or message object per body: a scene of 100 000
 * bodies costs its bytes. HandEncodedSceneTest pins the bytes to the builders'.
 */
final class SceneProto {
    private SceneProto() {
    }

    /** The scene of {@code run} with every body of {@code bodies}, encoded into {@code into} (cleared first). */
    static void encode(RunInfo run, BodyStates bodies, RoleBytes roles, Simulation simulation, ProtoBuffer into) {
        into.clear();
        into.string(Scene.KIND_FIELD_NUMBER, run.kind());
        into.string(Scene.ID_FIELD_NUMBER, run.sourceId());
        into.string(Scene.SOURCE_FILE_FIELD_NUMBER, run.sourceFile());
        into.string(Scene.SOURCE_SHA256_FIELD_NUMBER, run.sourceSha256());
        for (int i = 0, n = bodies.bodyCount(); i < n; i++) {
            int body = into.beginMessage(Scene.BODIES_FIELD_NUMBER);
            into.uint32(SceneBody.ID_FIELD_NUMBER, bodies.id(i));
            into.utf8(SceneBody.ROLE_FIELD_NUMBER, roles.of(simulation, bodies.id(i), bodies.tags(i)));
            into.uint64(SceneBody.TYPE_FIELD_NUMBER, ProtobufTraceWriter.typeNumber(bodies.type(i)));
            into.dbl(SceneBody.X_FIELD_NUMBER, bodies.x(i));
            into.dbl(SceneBody.Y_FIELD_NUMBER, bodies.y(i));
            into.dbl(SceneBody.ANGLE_FIELD_NUMBER, bodies.angle(i));
            shape(bodies.shape(i), into);
            into.endMessage(body);
        }
    }

    private static void shape(Shape shape, ProtoBuffer into) {
        if (shape instanceof CircleShape c) {
            int circle = into.beginMessage(SceneBody.CIRCLE_FIELD_NUMBER);
            point(Circle.CENTER_FIELD_NUMBER, c.center(), into);
            into.dbl(Circle.RADIUS_FIELD_NUMBER, c.radius());
            into.endMessage(circle);
        } else if (shape instanceof EdgeShape e) {
            segment(SceneBody.EDGE_FIELD_NUMBER, e.start(), e.end(), e.depth(), into);
        } else if (shape instanceof LineShape l) {
            segment(SceneBody.LINE_FIELD_NUMBER, l.start(), l.end(), 0.0, into);
        } else if (shape instanceof PolygonShape p) {
            int polygon = into.beginMessage(SceneBody.POLYGON_FIELD_NUMBER);
            List<Vec2> vertices = p.vertices();
            for (int k = 0, n = vertices.size(); k < n; k++) {
                point(Polygon.VERTICES_FIELD_NUMBER, vertices.get(k), into);
            }
            into.endMessage(polygon);
        }
    }

    /**
     * An {@code Edge}, or a {@code Line} with depth 0 (which is left out): a line's fields are an
     * edge's first two, start and end under the same numbers.
     */
    private static void segment(int field, Vec2 start, Vec2 end, double depth, ProtoBuffer into) {
        int segment = into.beginMessage(field);
        point(Edge.START_FIELD_NUMBER, start, into);
        point(Edge.END_FIELD_NUMBER, end, into);
        into.dbl(Edge.DEPTH_FIELD_NUMBER, depth);
        into.endMessage(segment);
    }

    /** A {@code Point}, present even at the origin (the builders set it). */
    private static void point(int field, Vec2 v, ProtoBuffer into) {
        int point = into.beginMessage(field);
        into.dbl(Point.X_FIELD_NUMBER, v.x());
        into.dbl(Point.Y_FIELD_NUMBER, v.y());
        into.endMessage(point);
    }
}
