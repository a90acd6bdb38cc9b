package spacetow.trace;

import com.google.protobuf.Timestamp;
import crappy.dynamics.BodyType;
import crappy.math.DMath;
import crappy.world.BodyStates;
import foxglove.ColorOuterClass.Color;
import foxglove.FrameTransformOuterClass.FrameTransform;
import foxglove.FrameTransformsOuterClass.FrameTransforms;
import foxglove.KeyValuePairOuterClass.KeyValuePair;
import foxglove.LogOuterClass.Log;
import foxglove.Point3OuterClass.Point3;
import foxglove.PoseOuterClass.Pose;
import foxglove.QuaternionOuterClass.Quaternion;
import foxglove.SceneEntityOuterClass.SceneEntity;
import foxglove.SceneUpdateOuterClass.SceneUpdate;
import foxglove.Vector3OuterClass.Vector3;
import java.nio.charset.StandardCharsets;
import spacetow.game.GameEvent;

/**
 * The Foxglove channels of a format-2 trace, in the official Protobuf schemas: the level's static
 * bodies once on {@code /foxglove/level} (its own topic, so the viewer, which shows the latest
 * message of every topic after a seek, keeps it on screen), the moving bodies and the connectors
 * on {@code /foxglove/scene} with every {@code /state} ({@link FoxgloveScene}), a transform per
 * moving body on {@code /foxglove/transforms} (frame {@code world} to a frame named after the
 * body's role, so a panel can follow {@code ship}), each game event on {@code /foxglove/log}, and
 * the contact arrows ({@link FoxgloveContacts}). Only for viewing: replays never read them.
 * Trigonometry goes through {@link DMath} ({@link Rotations}), so the bytes are reproducible.
 *
 * <p>Every message is encoded by hand into a {@link ProtoBuffer}, as the generated classes would
 * serialise it: fields in number order, zeros left out, every sub-message that the builders set
 * present even when empty (a timestamp at time 0, a position at the origin). The shared pieces
 * (timestamp, entity header, pose, point, colour) are here.
 */
final class FoxgloveProto {
    static final String WORLD_FRAME = "world";
    private static final byte[] WORLD_FRAME_BYTES = utf8(WORLD_FRAME);
    /** What the frame id {@code world} takes as a field. */
    private static final int WORLD_FRAME_FIELD_SIZE = utf8Size(WORLD_FRAME_BYTES);
    private static final byte[] LOG_NAME = utf8("spacetow");
    static final byte[] ROLE_KEY = utf8("role");
    private static final byte[] LEVEL = utf8("level");
    /** Colours as r, g, b, a: the level's static bodies, moving bodies, the tow rope, joints. */
    static final double[] LEVEL_COLOR = rgb(0.6f, 0.6f, 0.7f);
    static final double[] BODY_COLOR = rgb(1.0f, 0.8f, 0.2f);
    static final double[] ROPE_COLOR = rgb(0.3f, 0.9f, 1.0f);
    static final double[] JOINT_COLOR = rgb(1.0f, 0.63f, 0.19f);

    private FoxgloveProto() {
    }

    /**
     * Every static body of the read-out as a line strip or loop at its pose, as one entity
     * {@code level} (written once), encoded into {@code into} (cleared first).
     */
    static void level(BodyStates bodies, ProtoBuffer into) {
        into.clear();
        FoxgloveOutlines outlines = new FoxgloveOutlines();
        Rotations rotations = new Rotations();
        int entity = beginEntity(0, LEVEL, into);
        metadata(ROLE_KEY, LEVEL, into);
        for (int i = 0, n = bodies.bodyCount(); i < n; i++) {
            if (bodies.type(i) == BodyType.STATIC) {
                int id = bodies.id(i);
                rotations.angle(id, bodies.angle(i));
                outlines.line(id, bodies.shape(i), LEVEL_COLOR, bodies.x(i), bodies.y(i), rotations, into);
            }
        }
        into.endMessage(entity);
    }

    /**
     * Frame {@code world} to each moving body's frame, named after its role, encoded into
     * {@code into} (cleared first) from the read-out of the update's bodies, as the generated
     * {@code FrameTransforms} would serialise it: every sub-message present, zeros left out. The
     * rotations are those the update's scene computed ({@link Rotations}, by body id).
     */
    static void transforms(long logTime, BodyStates bodies, RoleBytes roles, Simulation simulation,
            Rotations rotations, ProtoBuffer into) {
        into.clear();
        int stamp = timestampSize(logTime);
        for (int i = 0, n = bodies.bodyCount(); i < n; i++) {
            if (bodies.type(i) == BodyType.STATIC) {
                continue;
            }
            int id = bodies.id(i);
            double x = bodies.x(i);
            double y = bodies.y(i);
            rotations.angle(id, bodies.angle(i));
            double qz = rotations.z(id);
            double qw = rotations.w(id);
            byte[] child = roles.of(simulation, id, bodies.tags(i));
            // Every length is known before a byte is written: one capacity check per transform, nothing moved.
            int transform = stamp + WORLD_FRAME_FIELD_SIZE + utf8Size(child) + ProtoBuffer.fieldSize(planeSize(x, y))
                    + ProtoBuffer.fieldSize(planeSize(qz, qw));
            byte[] bytes = into.room(ProtoBuffer.fieldSize(transform));
            int p = Wire.lengthPrefix(bytes, into.size(), FrameTransforms.TRANSFORMS_FIELD_NUMBER, transform);
            p = timestamp(bytes, p, FrameTransform.TIMESTAMP_FIELD_NUMBER, logTime);
            p = Wire.utf8(bytes, p, FrameTransform.PARENT_FRAME_ID_FIELD_NUMBER, WORLD_FRAME_BYTES);
            p = Wire.utf8(bytes, p, FrameTransform.CHILD_FRAME_ID_FIELD_NUMBER, child);
            p = plane(bytes, p, FrameTransform.TRANSLATION_FIELD_NUMBER, Vector3.X_FIELD_NUMBER, x,
                    Vector3.Y_FIELD_NUMBER, y);
            into.advanceTo(plane(bytes, p, FrameTransform.ROTATION_FIELD_NUMBER, Quaternion.Z_FIELD_NUMBER, qz,
                    Quaternion.W_FIELD_NUMBER, qw));
        }
    }

    /**
     * One game event, encoded into {@code into} (cleared first) as the generated {@code Log}
     * would serialise it; crashes and broken ropes are warnings. {@code description} is reused,
     * so this allocates nothing.
     */
    static void log(long logTime, long update, GameEvent event, ProtoBuffer into, EventDescription description) {
        String kind = event.kind();
        StringBuilder text = description.cleared();
        text.append("update ").append(update).append(": ");
        description.append(event);
        into.clear();
        timestamp(Log.TIMESTAMP_FIELD_NUMBER, logTime, into);
        into.uint64(Log.LEVEL_FIELD_NUMBER, kind.equals("crash") || kind.equals("tow_broken")
                ? Log.Level.WARNING_VALUE : Log.Level.INFO_VALUE);
        into.string(Log.MESSAGE_FIELD_NUMBER, text);
        into.utf8(Log.NAME_FIELD_NUMBER, LOG_NAME);
    }

    /** A {@code google.protobuf.Timestamp} field (present even at time 0), from nanoseconds. */
    static void timestamp(int field, long logTime, ProtoBuffer into) {
        byte[] bytes = into.room(timestampSize(logTime));
        into.advanceTo(timestamp(bytes, into.size(), field, logTime));
    }

    /** As above, stored at {@code at} of an array with room for {@link #timestampSize}; returns the position after it. */
    static int timestamp(byte[] into, int at, int field, long logTime) {
        long seconds = logTime / 1_000_000_000L;
        long nanos = logTime % 1_000_000_000L;
        int p = Wire.lengthPrefix(into, at, field, ProtoBuffer.uint64Size(seconds) + ProtoBuffer.uint64Size(nanos));
        p = Wire.uint64(into, p, Timestamp.SECONDS_FIELD_NUMBER, seconds);
        return Wire.uint64(into, p, Timestamp.NANOS_FIELD_NUMBER, nanos);
    }

    /** The bytes {@link #timestamp} writes for {@code logTime} (a field number below 16). */
    static int timestampSize(long logTime) {
        return ProtoBuffer.fieldSize(ProtoBuffer.uint64Size(logTime / 1_000_000_000L)
                + ProtoBuffer.uint64Size(logTime % 1_000_000_000L));
    }

    /**
     * Starts a {@code SceneEntity} of a {@code SceneUpdate}: its timestamp, frame {@code world}
     * and id; the caller adds metadata and primitives in field order and ends it with the mark.
     */
    static int beginEntity(long logTime, byte[] id, ProtoBuffer into) {
        int entity = into.beginMessage(SceneUpdate.ENTITIES_FIELD_NUMBER);
        timestamp(SceneEntity.TIMESTAMP_FIELD_NUMBER, logTime, into);
        entityHead(id, into);
        return entity;
    }

    /** A {@code SceneEntity}'s fields after its timestamp: frame {@code world} and the id. */
    static void entityHead(byte[] id, ProtoBuffer into) {
        into.utf8(SceneEntity.FRAME_ID_FIELD_NUMBER, WORLD_FRAME_BYTES);
        into.utf8(SceneEntity.ID_FIELD_NUMBER, id);
    }

    /** One {@code KeyValuePair} of an entity's metadata. */
    static void metadata(byte[] key, byte[] value, ProtoBuffer into) {
        int pair = into.beginMessage(SceneEntity.METADATA_FIELD_NUMBER);
        into.utf8(KeyValuePair.KEY_FIELD_NUMBER, key);
        into.utf8(KeyValuePair.VALUE_FIELD_NUMBER, value);
        into.endMessage(pair);
    }

    /**
     * A pose in the plane: position (x, y, 0), rotation about z by the quaternion (0, 0, qz, qw)
     * ({@link Rotations}; the identity is qz = 0, qw = 1, what sin and cos of 0 are).
     */
    static void pose(int field, double x, double y, double qz, double qw, ProtoBuffer into) {
        byte[] bytes = into.room(ProtoBuffer.fieldSize(poseSize(x, y, qz, qw)));
        into.advanceTo(pose(bytes, into.size(), field, x, y, qz, qw));
    }

    /** As above, stored at {@code at} of an array with room for it; returns the position after it. */
    static int pose(byte[] into, int at, int field, double x, double y, double qz, double qw) {
        int p = Wire.lengthPrefix(into, at, field, poseSize(x, y, qz, qw));
        p = plane(into, p, Pose.POSITION_FIELD_NUMBER, Vector3.X_FIELD_NUMBER, x, Vector3.Y_FIELD_NUMBER, y);
        return plane(into, p, Pose.ORIENTATION_FIELD_NUMBER, Quaternion.Z_FIELD_NUMBER, qz, Quaternion.W_FIELD_NUMBER,
                qw);
    }

    /** The length of the message {@link #pose} writes (its tag and length left out). */
    static int poseSize(double x, double y, double qz, double qw) {
        return ProtoBuffer.fieldSize(planeSize(x, y)) + ProtoBuffer.fieldSize(planeSize(qz, qw));
    }

    /**
     * The length of a message of two doubles in fields below 16: a {@code Vector3} or
     * {@code Point3} (x, y), or a {@code Quaternion} (z, w).
     */
    private static int planeSize(double first, double second) {
        return ProtoBuffer.doubleSize(first) + ProtoBuffer.doubleSize(second);
    }

    /** A message of two doubles (a position, a translation, a point, a rotation about z) at {@code at}. */
    private static int plane(byte[] into, int at, int field, int firstField, double first, int secondField,
            double second) {
        int p = Wire.lengthPrefix(into, at, field, planeSize(first, second));
        p = Wire.dbl(into, p, firstField, first);
        return Wire.dbl(into, p, secondField, second);
    }

    /** A {@code Point3} in the plane (z = 0). */
    static void point(int field, double x, double y, ProtoBuffer into) {
        byte[] bytes = into.room(ProtoBuffer.fieldSize(planeSize(x, y)));
        into.advanceTo(plane(bytes, into.size(), field, Point3.X_FIELD_NUMBER, x, Point3.Y_FIELD_NUMBER, y));
    }

    /** A {@code Color} from r, g, b, a. */
    static void color(int field, double[] rgba, ProtoBuffer into) {
        int color = into.beginMessage(field);
        into.dbl(Color.R_FIELD_NUMBER, rgba[0]);
        into.dbl(Color.G_FIELD_NUMBER, rgba[1]);
        into.dbl(Color.B_FIELD_NUMBER, rgba[2]);
        into.dbl(Color.A_FIELD_NUMBER, rgba[3]);
        into.endMessage(color);
    }

    /** The bytes {@link ProtoBuffer#utf8} writes for {@code value} (a field number below 16). */
    static int utf8Size(byte[] value) {
        return value.length == 0 ? 0 : ProtoBuffer.fieldSize(value.length);
    }

    /** An opaque colour from single-precision components, as the viewer's palette was chosen. */
    private static double[] rgb(float r, float g, float b) {
        return new double[] {r, g, b, 1.0};
    }

    static byte[] utf8(String text) {
        return text.getBytes(StandardCharsets.UTF_8);
    }
}
