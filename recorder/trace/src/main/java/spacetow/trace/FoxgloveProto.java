package spacetow.trace;

import com.google.protobuf.Timestamp;
import crappy.dynamics.BodyType;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.BodySnapshot;
import crappy.world.BodyStates;
import crappy.world.ConnectorSnapshot;
import crappy.world.JointSnapshot;
import crappy.world.WorldSnapshot;
import foxglove.ColorOuterClass.Color;
import foxglove.FrameTransformOuterClass.FrameTransform;
import foxglove.FrameTransformsOuterClass.FrameTransforms;
import foxglove.KeyValuePairOuterClass.KeyValuePair;
import foxglove.LinePrimitiveOuterClass.LinePrimitive;
import foxglove.LogOuterClass.Log;
import foxglove.Point3OuterClass.Point3;
import foxglove.PoseOuterClass.Pose;
import foxglove.QuaternionOuterClass.Quaternion;
import foxglove.SceneEntityDeletionOuterClass.SceneEntityDeletion;
import foxglove.SceneEntityOuterClass.SceneEntity;
import foxglove.SceneUpdateOuterClass.SceneUpdate;
import foxglove.Vector3OuterClass.Vector3;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.TreeSet;
import spacetow.game.GameEvent;

/**
 * The Foxglove channels of a format-2 trace, in the official Protobuf schemas: the level's static
 * bodies once on {@code /foxglove/level} (its own topic, so the viewer, which shows the latest
 * message of every topic after a seek, keeps it on screen), the moving bodies and the connectors
 * on {@code /foxglove/scene} with every {@code /state}, a transform per moving body on
 * {@code /foxglove/transforms} (frame {@code world} to a frame named after the body's role, so a
 * panel can follow {@code ship}), and each game event on {@code /foxglove/log}. Only for viewing:
 * replays never read them. Trigonometry goes through {@link DMath}, so the bytes are reproducible.
 */
final class FoxgloveProto {
    static final String WORLD_FRAME = "world";
    private static final byte[] WORLD_FRAME_BYTES = WORLD_FRAME.getBytes(StandardCharsets.UTF_8);
    private static final byte[] LOG_NAME = "spacetow".getBytes(StandardCharsets.UTF_8);
    private static final Color LEVEL_COLOR = color(0.6f, 0.6f, 0.7f);
    private static final Color BODY_COLOR = color(1.0f, 0.8f, 0.2f);
    private static final Color ROPE_COLOR = color(0.3f, 0.9f, 1.0f);
    private static final Color JOINT_COLOR = color(1.0f, 0.63f, 0.19f);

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

    /**
     * Frame {@code world} to each moving body's frame, named after its role, encoded into
     * {@code into} (cleared first) from the read-out of the update's bodies, as the generated
     * {@code FrameTransforms} would serialise it: every sub-message present, zeros left out.
     */
    static void transforms(long logTime, BodyStates bodies, RoleBytes roles, Simulation simulation, ProtoBuffer into) {
        into.clear();
        for (int i = 0, n = bodies.bodyCount(); i < n; i++) {
            if (bodies.type(i) == BodyType.STATIC) {
                continue;
            }
            int transform = into.beginMessage(FrameTransforms.TRANSFORMS_FIELD_NUMBER);
            timestamp(FrameTransform.TIMESTAMP_FIELD_NUMBER, logTime, into);
            into.utf8(FrameTransform.PARENT_FRAME_ID_FIELD_NUMBER, WORLD_FRAME_BYTES);
            into.utf8(FrameTransform.CHILD_FRAME_ID_FIELD_NUMBER, roles.of(simulation, bodies.id(i), bodies.tags(i)));
            int translation = into.beginMessage(FrameTransform.TRANSLATION_FIELD_NUMBER);
            into.dbl(Vector3.X_FIELD_NUMBER, bodies.x(i));
            into.dbl(Vector3.Y_FIELD_NUMBER, bodies.y(i));
            into.endMessage(translation);
            int rotation = into.beginMessage(FrameTransform.ROTATION_FIELD_NUMBER);
            double half = bodies.angle(i) * 0.5;
            into.dbl(Quaternion.Z_FIELD_NUMBER, DMath.sin(half));
            into.dbl(Quaternion.W_FIELD_NUMBER, DMath.cos(half));
            into.endMessage(rotation);
            into.endMessage(transform);
        }
    }

    /**
     * One game event, encoded into {@code into} (cleared first) as the generated {@code Log}
     * would serialise it; crashes and broken ropes are warnings. {@code text} is a reused builder.
     */
    static void log(long logTime, long update, GameEvent event, ProtoBuffer into, StringBuilder text) {
        String kind = event.kind();
        text.setLength(0);
        text.append("update ").append(update).append(": ");
        EventJson.describe(event, text);
        into.clear();
        timestamp(Log.TIMESTAMP_FIELD_NUMBER, logTime, into);
        into.uint64(Log.LEVEL_FIELD_NUMBER, kind.equals("crash") || kind.equals("tow_broken")
                ? Log.Level.WARNING_VALUE : Log.Level.INFO_VALUE);
        into.string(Log.MESSAGE_FIELD_NUMBER, text);
        into.utf8(Log.NAME_FIELD_NUMBER, LOG_NAME);
    }

    /** A {@code google.protobuf.Timestamp} field (present even at time 0), from nanoseconds. */
    private static void timestamp(int field, long logTime, ProtoBuffer into) {
        int mark = into.beginMessage(field);
        into.uint64(Timestamp.SECONDS_FIELD_NUMBER, logTime / 1_000_000_000L);
        into.uint64(Timestamp.NANOS_FIELD_NUMBER, logTime % 1_000_000_000L);
        into.endMessage(mark);
    }

    private static SceneEntity.Builder entity(long logTime, String id, String role) {
        return SceneEntity.newBuilder().setTimestamp(timestamp(logTime)).setFrameId(WORLD_FRAME).setId(id)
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
}
