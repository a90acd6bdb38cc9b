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
 * 24 points are not computed again every update. The line's length is computed from the pose's
 * before it is written ({@link #lineSize}), so no written byte moves to make room for a length.
 */
final class FoxgloveOutlines {
    private static final double THICKNESS = 0.03;

    private Shape[] shapes = new Shape[16];
    private double[][] colors = new double[16][];
    private byte[][] fields = new byte[16][];
    private byte[][] entityIds = new byte[16][];
    /** Where an outline's fields are encoded before they are kept: a circle's are about 500 bytes. */
    private final ProtoBuffer scratch = new ProtoBuffer(1024);
    /** The shape and colour whose fields were encoded last, and those fields. */
    private Shape lastShape;
    private double[] lastColor;
    private byte[] lastFields;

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
        double qz = rotations.z(id);
        double qw = rotations.w(id);
        int size = lineSize(id, shape, color, FoxgloveProto.poseSize(x, y, qz, qw));
        byte[] bytes = into.room(ProtoBuffer.fieldSize(size));
        into.advanceTo(line(id, size, x, y, qz, qw, bytes, into.size()));
    }

    /**
     * The length of body {@code id}'s {@code LinePrimitive} with a pose of {@code poseSize}
     * ({@link FoxgloveProto#poseSize}), its constant fields encoded first if the shape or colour is
     * new; an entity computes its own length from it before writing a byte.
     */
    int lineSize(int id, Shape shape, double[] color, int poseSize) {
        grow(id);
        if (shapes[id] != shape || colors[id] != color) {
            fields[id] = fields(shape, color);
            shapes[id] = shape;
            colors[id] = color;
        }
        return ProtoBuffer.uint64Size(type(shape)) + ProtoBuffer.fieldSize(poseSize) + fields[id].length;
    }

    /**
     * Body {@code id}'s line at the pose, {@code size} being what {@link #lineSize} gave for that
     * pose, stored at {@code at} of an array with room for it; returns the position after it.
     */
    int line(int id, int size, double x, double y, double qz, double qw, byte[] into, int at) {
        int p = Wire.lengthPrefix(into, at, SceneEntity.LINES_FIELD_NUMBER, size);
        p = Wire.uint64(into, p, LinePrimitive.TYPE_FIELD_NUMBER, type(shapes[id]));
        p = FoxgloveProto.pose(into, p, LinePrimitive.POSE_FIELD_NUMBER, x, y, qz, qw);
        return Wire.raw(into, p, fields[id]);
    }

    private static int type(Shape shape) {
        return closed(shape) ? LinePrimitive.Type.LINE_LOOP_VALUE : LinePrimitive.Type.LINE_STRIP_VALUE;
    }

    private static boolean closed(Shape shape) {
        return shape instanceof PolygonShape || shape instanceof CircleShape;
    }

    /**
     * The fields after the pose of {@code shape} in {@code color}: those of the last shape encoded
     * when it is equal (a scene of a thousand equal circles encodes one), else encoded now.
     */
    private byte[] fields(Shape shape, double[] color) {
        if (color != lastColor || !shape.equals(lastShape)) {
            lastFields = fieldsAfterPose(shape, color);
            lastShape = shape;
            lastColor = color;
        }
        return lastFields;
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
