package spacetow.trace;

import com.google.protobuf.Timestamp;
import crappy.dynamics.BodyType;
import crappy.dynamics.ContactPoint;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.BodySnapshot;
import crappy.world.ConnectorSnapshot;
import crappy.world.JointSnapshot;
import crappy.world.WorldSnapshot;
import foxglove.ArrowPrimitiveOuterClass.ArrowPrimitive;
import foxglove.ColorOuterClass.Color;
import foxglove.KeyValuePairOuterClass.KeyValuePair;
import foxglove.LinePrimitiveOuterClass.LinePrimitive;
import foxglove.Point3OuterClass.Point3;
import foxglove.PoseOuterClass.Pose;
import foxglove.QuaternionOuterClass.Quaternion;
import foxglove.SceneEntityDeletionOuterClass.SceneEntityDeletion;
import foxglove.SceneEntityOuterClass.SceneEntity;
import foxglove.SceneUpdateOuterClass.SceneUpdate;
import foxglove.Vector3OuterClass.Vector3;
import java.util.List;
import java.util.TreeSet;

/**
 * The Foxglove scene updates ({@code /foxglove/level}, {@code /foxglove/scene},
 * {@code /foxglove/contacts}) as the recorder built them with the generated Protobuf builders from
 * world snapshots, before it encoded them by hand: the reference {@link FoxgloveSceneBytesTest}
 * holds the hand-encoded bytes to.
 */
final class FoxgloveBuilders {
    private static final Color LEVEL_COLOR = color(0.6f, 0.6f, 0.7f);
    private static final Color BODY_COLOR = color(1.0f, 0.8f, 0.2f);
    private static final Color ROPE_COLOR = color(0.3f, 0.9f, 1.0f);
    private static final Color JOINT_COLOR = color(1.0f, 0.63f, 0.19f);
    /** Arrow size in metres: long enough to see at a level's scale, the same for every point. */
    private static final double SHAFT_LENGTH = 0.25;
    private static final double SHAFT_DIAMETER = 0.02;
    private static final double HEAD_LENGTH = 0.08;
    private static final double HEAD_DIAMETER = 0.06;
    private static final Color TOUCHING = Color.newBuilder().setR(1.0).setG(0.2).setB(0.2).setA(1.0).build();
    private static final Color SPECULATIVE = Color.newBuilder().setR(0.6).setG(0.6).setB(0.6).setA(0.8).build();

    /** Ids of moving bodies drawn by the last update, to delete the ones that went away. */
    private TreeSet<Integer> shown = new TreeSet<>();

    /** Every static body as a line strip or loop at its pose, as one entity {@code level}. */
    static byte[] level(List<BodySnapshot> bodies) {
        SceneEntity.Builder level = entity(0, "level", "level");
        for (BodySnapshot b : bodies) {
            if (b.type() == BodyType.STATIC) {
                level.addLines(outline(b, LEVEL_COLOR));
            }
        }
        return SceneUpdate.newBuilder().addEntities(level).build().toByteArray();
    }

    /** Moving bodies at their poses, the connectors, and deletions for moving bodies gone since the last call. */
    byte[] moving(long logTime, WorldSnapshot snapshot, Simulation simulation) {
        SceneUpdate.Builder update = SceneUpdate.newBuilder();
        TreeSet<Integer> now = new TreeSet<>();
        for (BodySnapshot b : snapshot.bodies()) {
            if (b.type() != BodyType.STATIC) {
                now.add(b.id());
                update.addEntities(entity(logTime, "body " + b.id(), simulation.role(b.id(), b.tags()))
                        .addLines(outline(b, BODY_COLOR)));
            }
        }
        for (int id : shown) {
            if (!now.contains(id)) {
                update.addDeletions(SceneEntityDeletion.newBuilder().setTimestamp(timestamp(logTime))
                        .setType(SceneEntityDeletion.Type.MATCHING_ID).setId("body " + id));
            }
        }
        LinePrimitive.Builder rope = LinePrimitive.newBuilder().setType(LinePrimitive.Type.LINE_LIST)
                .setPose(pose(0.0, 0.0, 0.0)).setThickness(0.02).setColor(ROPE_COLOR);
        for (ConnectorSnapshot c : snapshot.connectors()) {
            rope.addPoints(point(c.anchorAx(), c.anchorAy())).addPoints(point(c.anchorBx(), c.anchorBy()));
        }
        update.addEntities(entity(logTime, "connectors", "connectors").addLines(rope));
        if (!snapshot.joints().isEmpty()) {
            update.addEntities(entity(logTime, "joints", "joints").addLines(joints(snapshot)));
        }
        shown = now;
        return update.build().toByteArray();
    }

    /** Half the size (m) of the cross drawn at a joint's anchor on body B. */
    private static final double JOINT_MARK = 0.05;

    /** Every joint as a segment between its anchors, with a small cross at the anchor on body B. */
    private static LinePrimitive joints(WorldSnapshot snapshot) {
        LinePrimitive.Builder lines = LinePrimitive.newBuilder().setType(LinePrimitive.Type.LINE_LIST)
                .setPose(pose(0.0, 0.0, 0.0)).setThickness(0.02).setColor(JOINT_COLOR);
        for (JointSnapshot j : snapshot.joints()) {
            double x = j.anchorBx();
            double y = j.anchorBy();
            lines.addPoints(point(j.anchorAx(), j.anchorAy())).addPoints(point(x, y));
            lines.addPoints(point(x - JOINT_MARK, y)).addPoints(point(x + JOINT_MARK, y));
            lines.addPoints(point(x, y - JOINT_MARK)).addPoints(point(x, y + JOINT_MARK));
        }
        return lines.build();
    }

    private static SceneEntity.Builder entity(long logTime, String id, String role) {
        return SceneEntity.newBuilder().setTimestamp(timestamp(logTime)).setFrameId(FoxgloveProto.WORLD_FRAME).setId(id)
                .addMetadata(KeyValuePair.newBuilder().setKey("role").setValue(role));
    }

    /** The body's outline in its own frame, placed by its pose; polygons and circles closed. */
    private static LinePrimitive outline(BodySnapshot body, Color color) {
        boolean closed = body.shape() instanceof PolygonShape || body.shape() instanceof CircleShape;
        LinePrimitive.Builder line = LinePrimitive.newBuilder()
                .setType(closed ? LinePrimitive.Type.LINE_LOOP : LinePrimitive.Type.LINE_STRIP)
                .setPose(pose(body.x(), body.y(), body.angle())).setThickness(0.03).setColor(color);
        for (Vec2 p : FoxgloveView.outline(body.shape())) {
            line.addPoints(point(p.x(), p.y()));
        }
        return line.build();
    }

    /** A pose in the plane: position (x, y, 0), rotation by {@code angle} about z. */
    private static Pose pose(double x, double y, double angle) {
        return Pose.newBuilder().setPosition(Vector3.newBuilder().setX(x).setY(y))
                .setOrientation(Quaternion.newBuilder().setZ(DMath.sin(angle * 0.5)).setW(DMath.cos(angle * 0.5)))
                .build();
    }

    private static Point3 point(double x, double y) {
        return Point3.newBuilder().setX(x).setY(y).build();
    }

    private static Color color(float r, float g, float b) {
        return Color.newBuilder().setR(r).setG(g).setB(b).setA(1.0).build();
    }

    static Timestamp timestamp(long logTime) {
        return Timestamp.newBuilder().setSeconds(logTime / 1_000_000_000L).setNanos((int) (logTime % 1_000_000_000L))
                .build();
    }

    static byte[] arrows(long logTime, long update, List<ContactPoint> points) {
        SceneEntity.Builder entity = SceneEntity.newBuilder().setTimestamp(timestamp(logTime))
                .setFrameId(FoxgloveProto.WORLD_FRAME).setId("contacts")
                .addMetadata(KeyValuePair.newBuilder().setKey("update").setValue(Long.toString(update)));
        for (ContactPoint p : points) {
            entity.addArrows(ArrowPrimitive.newBuilder().setPose(along(p)).setShaftLength(SHAFT_LENGTH)
                    .setShaftDiameter(SHAFT_DIAMETER).setHeadLength(HEAD_LENGTH).setHeadDiameter(HEAD_DIAMETER)
                    .setColor(p.separation() <= 0.0 ? TOUCHING : SPECULATIVE));
        }
        return SceneUpdate.newBuilder().addEntities(entity).build().toByteArray();
    }

    /** An arrow points along its pose's x axis: the pose sits at the point, turned to the normal about z. */
    private static Pose along(ContactPoint p) {
        double half = 0.5 * DMath.atan2(p.normalY(), p.normalX());
        return Pose.newBuilder().setPosition(Vector3.newBuilder().setX(p.x()).setY(p.y()))
                .setOrientation(Quaternion.newBuilder().setZ(DMath.sin(half)).setW(DMath.cos(half))).build();
    }
}
