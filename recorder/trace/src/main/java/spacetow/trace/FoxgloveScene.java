package spacetow.trace;

import crappy.dynamics.BodyType;
import crappy.geometry.Shape;
import crappy.world.BodyStates;
import foxglove.LinePrimitiveOuterClass.LinePrimitive;
import foxglove.SceneEntityDeletionOuterClass.SceneEntityDeletion;
import foxglove.SceneEntityOuterClass.SceneEntity;
import foxglove.SceneUpdateOuterClass.SceneUpdate;
import java.util.Arrays;

/**
 * The {@code /foxglove/scene} message of every recorded update ({@code foxglove.SceneUpdate}),
 * encoded by hand into the reused buffer straight from the read-out of the world's state: a
 * deletion for each moving body drawn by the last update and gone now, an entity per moving body
 * (its outline at its pose, {@link FoxgloveOutlines}), one entity {@code connectors} with every
 * tow rope as a segment (written even without ropes, so an update without them clears the last
 * one's), and one entity {@code joints} when the world has joints. Allocates nothing once the
 * bodies have been seen; the bytes are what the generated builders wrote from a snapshot. What of a
 * body's entity does not change from update to update (its frame, id, role and its outline's
 * points and colour) is encoded once, and each update writes the timestamp and the pose around
 * those bytes with every length computed first, the whole entity stored with one capacity check
 * ({@link Wire}).
 */
final class FoxgloveScene {
    private static final byte[] CONNECTORS = FoxgloveProto.utf8("connectors");
    private static final byte[] JOINTS = FoxgloveProto.utf8("joints");
    private static final double SEGMENT_THICKNESS = 0.02;
    /** The constant fields of the segment entities, encoded once: frame, id and role; a line list's start; colours. */
    private static final byte[] CONNECTORS_HEAD = segmentsHead(CONNECTORS);
    private static final byte[] JOINTS_HEAD = segmentsHead(JOINTS);
    private static final byte[] LINE_LIST_START = lineListStart();
    private static final byte[] ROPE_COLOR_FIELD = colorField(FoxgloveProto.ROPE_COLOR);
    private static final byte[] JOINT_COLOR_FIELD = colorField(FoxgloveProto.JOINT_COLOR);
    /** Half the size (m) of the cross drawn at a joint's anchor on body B. */
    private static final double JOINT_MARK = 0.05;

    private final FoxgloveOutlines outlines = new FoxgloveOutlines();
    /** Ids of the moving bodies drawn by the last update, ascending, to delete the ones that went away. */
    private int[] shown = new int[16];
    private int shownCount;
    private int[] now = new int[16];
    /** Each moving body's frame id, entity id and role metadata as bytes, by id, and the role bytes they were made from. */
    private byte[][] heads = new byte[16][];
    private byte[][] headRoles = new byte[16][];
    /** Where a body's head is encoded before it is kept: small, as a head is a few dozen bytes. */
    private final ProtoBuffer scratch = new ProtoBuffer(64);

    /** Encodes the update's scene into {@code into} (cleared first), each body's rotation through {@code rotations}. */
    void moving(long logTime, BodyStates bodies, RoleBytes roles, Simulation simulation, Rotations rotations,
            ProtoBuffer into) {
        into.clear();
        int nowCount = movingIds(bodies);
        int stamp = FoxgloveProto.timestampSize(logTime);
        deletions(logTime, stamp, nowCount, into);
        for (int i = 0, n = bodies.bodyCount(); i < n; i++) {
            if (bodies.type(i) == BodyType.STATIC) {
                continue;
            }
            int id = bodies.id(i);
            rotations.angle(id, bodies.angle(i));
            entity(logTime, stamp, id, roles.of(simulation, id, bodies.tags(i)), bodies.shape(i), bodies.x(i),
                    bodies.y(i), rotations.z(id), rotations.w(id), into);
        }
        connectors(logTime, bodies, into);
        if (bodies.jointCount() > 0) {
            joints(logTime, bodies, into);
        }
        int[] last = shown;
        shown = now;
        now = last;
        shownCount = nowCount;
    }

    /**
     * A moving body's entity: the update's timestamp, then its frame, id and role as bytes kept
     * from the last update (they change only with its role), then its outline at its pose. Every
     * length is computed before the first byte is written, so no byte moves afterwards.
     */
    private void entity(long logTime, int stamp, int id, byte[] role, Shape shape, double x, double y, double qz,
            double qw, ProtoBuffer into) {
        byte[] head = head(id, role);
        int line = outlines.lineSize(id, shape, FoxgloveProto.BODY_COLOR, FoxgloveProto.poseSize(x, y, qz, qw));
        int entity = stamp + head.length + ProtoBuffer.fieldSize(line);
        byte[] bytes = into.room(ProtoBuffer.fieldSize(entity));
        int p = Wire.lengthPrefix(bytes, into.size(), SceneUpdate.ENTITIES_FIELD_NUMBER, entity);
        p = FoxgloveProto.timestamp(bytes, p, SceneEntity.TIMESTAMP_FIELD_NUMBER, logTime);
        p = Wire.raw(bytes, p, head);
        into.advanceTo(outlines.line(id, line, x, y, qz, qw, bytes, p));
    }

    /** Frame id, entity id and role metadata of body {@code id}, encoded again only when its role's bytes change. */
    private byte[] head(int id, byte[] role) {
        if (id >= heads.length) {
            int capacity = Math.max(id + 1, 2 * heads.length);
            heads = Arrays.copyOf(heads, capacity);
            headRoles = Arrays.copyOf(headRoles, capacity);
        }
        if (headRoles[id] != role) {
            scratch.clear();
            FoxgloveProto.entityHead(outlines.entityId(id), scratch);
            FoxgloveProto.metadata(FoxgloveProto.ROLE_KEY, role, scratch);
            heads[id] = scratch.toByteArray();
            headRoles[id] = role;
        }
        return heads[id];
    }

    /** The ids of the moving bodies into {@link #now}, ascending (the read-out is in id order); returns how many. */
    private int movingIds(BodyStates bodies) {
        int count = 0;
        for (int i = 0, n = bodies.bodyCount(); i < n; i++) {
            if (bodies.type(i) != BodyType.STATIC) {
                if (count == now.length) {
                    now = Arrays.copyOf(now, 2 * count);
                }
                now[count++] = bodies.id(i);
            }
        }
        return count;
    }

    /** A deletion (by id, the default type) for every id shown last time and not now: both lists ascending. */
    private void deletions(long logTime, int stamp, int nowCount, ProtoBuffer into) {
        int j = 0;
        for (int i = 0; i < shownCount; i++) {
            int id = shown[i];
            while (j < nowCount && now[j] < id) {
                j++;
            }
            if (j < nowCount && now[j] == id) {
                continue;
            }
            byte[] entityId = outlines.entityId(id);
            // MATCHING_ID is the type's zero, which is left out.
            into.lengthPrefix(SceneUpdate.DELETIONS_FIELD_NUMBER, stamp + FoxgloveProto.utf8Size(entityId));
            FoxgloveProto.timestamp(SceneEntityDeletion.TIMESTAMP_FIELD_NUMBER, logTime, into);
            into.uint64(SceneEntityDeletion.TYPE_FIELD_NUMBER, SceneEntityDeletion.Type.MATCHING_ID_VALUE);
            into.utf8(SceneEntityDeletion.ID_FIELD_NUMBER, entityId);
        }
    }

    /** Every connector (the tow rope) as a segment between its world anchors. */
    private static void connectors(long logTime, BodyStates bodies, ProtoBuffer into) {
        int entity = beginSegments(logTime, CONNECTORS_HEAD, into);
        int line = beginLineList(into);
        for (int c = 0, n = bodies.connectorCount(); c < n; c++) {
            FoxgloveProto.point(LinePrimitive.POINTS_FIELD_NUMBER, bodies.connectorAnchorAx(c),
                    bodies.connectorAnchorAy(c), into);
            FoxgloveProto.point(LinePrimitive.POINTS_FIELD_NUMBER, bodies.connectorAnchorBx(c),
                    bodies.connectorAnchorBy(c), into);
        }
        into.raw(ROPE_COLOR_FIELD);
        into.endMessage(line);
        into.endMessage(entity);
    }

    /** Every joint as a segment between its anchors, with a small cross at the anchor on body B. */
    private static void joints(long logTime, BodyStates bodies, ProtoBuffer into) {
        int entity = beginSegments(logTime, JOINTS_HEAD, into);
        int line = beginLineList(into);
        for (int j = 0, n = bodies.jointCount(); j < n; j++) {
            double x = bodies.jointAnchorBx(j);
            double y = bodies.jointAnchorBy(j);
            point(bodies.jointAnchorAx(j), bodies.jointAnchorAy(j), into);
            point(x, y, into);
            point(x - JOINT_MARK, y, into);
            point(x + JOINT_MARK, y, into);
            point(x, y - JOINT_MARK, into);
            point(x, y + JOINT_MARK, into);
        }
        into.raw(JOINT_COLOR_FIELD);
        into.endMessage(line);
        into.endMessage(entity);
    }

    /** Starts an entity of segments: the update's timestamp, then its constant frame, id and role ({@link #segmentsHead}). */
    private static int beginSegments(long logTime, byte[] head, ProtoBuffer into) {
        int entity = into.beginMessage(SceneUpdate.ENTITIES_FIELD_NUMBER);
        FoxgloveProto.timestamp(SceneEntity.TIMESTAMP_FIELD_NUMBER, logTime, into);
        into.raw(head);
        return entity;
    }

    /** A line list in world coordinates, up to its points: its constant fields ({@link #LINE_LIST_START}). */
    private static int beginLineList(ProtoBuffer into) {
        int line = into.beginMessage(SceneEntity.LINES_FIELD_NUMBER);
        into.raw(LINE_LIST_START);
        return line;
    }

    /** Frame, id and role of an entity whose id is also its role ({@code connectors}, {@code joints}). */
    private static byte[] segmentsHead(byte[] name) {
        ProtoBuffer head = new ProtoBuffer();
        FoxgloveProto.entityHead(name, head);
        FoxgloveProto.metadata(FoxgloveProto.ROLE_KEY, name, head);
        return head.toByteArray();
    }

    /** A line list's type, its pose (the identity: world coordinates) and thickness. */
    private static byte[] lineListStart() {
        ProtoBuffer start = new ProtoBuffer();
        start.uint64(LinePrimitive.TYPE_FIELD_NUMBER, LinePrimitive.Type.LINE_LIST_VALUE);
        FoxgloveProto.pose(LinePrimitive.POSE_FIELD_NUMBER, 0.0, 0.0, 0.0, 1.0, start);
        start.dbl(LinePrimitive.THICKNESS_FIELD_NUMBER, SEGMENT_THICKNESS);
        return start.toByteArray();
    }

    private static byte[] colorField(double[] rgba) {
        ProtoBuffer color = new ProtoBuffer();
        FoxgloveProto.color(LinePrimitive.COLOR_FIELD_NUMBER, rgba, color);
        return color.toByteArray();
    }

    private static void point(double x, double y, ProtoBuffer into) {
        FoxgloveProto.point(LinePrimitive.POINTS_FIELD_NUMBER, x, y, into);
    }
}
