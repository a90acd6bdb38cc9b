package spacetow.trace;

import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.Vec2;
import foxglove.LinePrimitiveOuterClass.LinePrimitive;
import foxglove.SceneEntityOuterClass.SceneEntity;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.List;

/**
 * Each body's outline as a Foxglove {@code LinePrimitive} and its entity id ({@code body N}), by
 * body id. A body's outline lies in its own frame, so of a line's fields only the pose changes from
 * update to update: the others (type, thickness, the points, the colour) are encoded once, when the
 * body is first drawn or its shape or colour changes (shapes are immutable and compared by
 * identity), and copied as bytes after the pose. Drawing a body then costs its pose, and a circle's
 * 24 points are not computed again every update.
 */
final class FoxgloveOutlines {
    private static final double THICKNESS = 0.03;

    private Shape[] shapes = new Shape[16];
    private double[][] colors = new double[16][];
    private byte[][] fields = new byte[16][];
    private byte[][] entityIds = new byte[16][];
    private final ProtoBuffer scratch = new ProtoBuffer();

    /** {@code body N}, encoded once per id. */
    byte[] entityId(int id) {
        grow(id);
        byte[] bytes = entityIds[id];
        if (bytes == null) {
            bytes = ("body " + id).getBytes(StandardCharsets.UTF_8);
            entityIds[id] = bytes;
        }
        return bytes;
    }

    /** The body's outline in its own frame, placed at (x, y) turned by its rotation in {@code rotations}; polygons and circles closed. */
    void line(int id, Shape shape, double[] color, double x, double y, Rotations rotations, ProtoBuffer into) {
        grow(id);
        if (shapes[id] != shape || colors[id] != color) {
            fields[id] = fieldsAfterPose(shape, color);
            shapes[id] = shape;
            colors[id] = color;
        }
        int line = into.beginMessage(SceneEntity.LINES_FIELD_NUMBER);
        into.uint64(LinePrimitive.TYPE_FIELD_NUMBER, closed(shape) ? LinePrimitive.Type.LINE_LOOP_VALUE
                : LinePrimitive.Type.LINE_STRIP_VALUE);
        FoxgloveProto.pose(LinePrimitive.POSE_FIELD_NUMBER, x, y, rotations.z(id), rotations.w(id), into);
        into.raw(fields[id]);
        into.endMessage(line);
    }

    private static boolean closed(Shape shape) {
        return shape instanceof PolygonShape || shape instanceof CircleShape;
    }

    /** Thickness, points (field order: 3, 5) and colour (6) of the shape's outline. */
    private byte[] fieldsAfterPose(Shape shape, double[] color) {
        scratch.clear();
        scratch.dbl(LinePrimitive.THICKNESS_FIELD_NUMBER, THICKNESS);
        List<Vec2> outline = FoxgloveView.outline(shape);
        for (int i = 0, n = outline.size(); i < n; i++) {
            Vec2 p = outline.get(i);
            FoxgloveProto.point(LinePrimitive.POINTS_FIELD_NUMBER, p.x(), p.y(), scratch);
        }
        FoxgloveProto.color(LinePrimitive.COLOR_FIELD_NUMBER, color, scratch);
        return scratch.toByteArray();
    }

    private void grow(int id) {
        if (id >= shapes.length) {
            int capacity = Math.max(id + 1, 2 * shapes.length);
            shapes = Arrays.copyOf(shapes, capacity);
            colors = Arrays.copyOf(colors, capacity);
            fields = Arrays.copyOf(fields, capacity);
            entityIds = Arrays.copyOf(entityIds, capacity);
        }
    }
}
