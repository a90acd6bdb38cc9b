package spacetow.trace;

import crappy.dynamics.BodyType;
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
 * bodies have been seen; the bytes are what the generated builders wrote from a snapshot.
 */
final class FoxgloveScene {
    private static final byte[] CONNECTORS = FoxgloveProto.utf8("connectors");
    private static final byte[] JOINTS = FoxgloveProto.utf8("joints");
    private static final double SEGMENT_THICKNESS = 0.02;
    /** Half the size (m) of the cross drawn at a joint's anchor on body B. */
    private static final double JOINT_MARK = 0.05;

    private final FoxgloveOutlines outlines = new FoxgloveOutlines();
    /** Ids of the moving bodies drawn by the last update, ascending, to delete the ones that went away. */
    private int[] shown = new int[16];
    private int shownCount;
    private int[] now = new int[16];

    /** Encodes the update's scene into {@code into} (cleared first), each body's rotation through {@code rotations}. */
    void moving(long logTime, BodyStates bodies, RoleBytes roles, Simulation simulation, Rotations rotations,
            ProtoBuffer into) {
        into.clear();
        int nowCount = movingIds(bodies);
        deletions(logTime, nowCount, into);
        for (int i = 0, n = bodies.bodyCount(); i < n; i++) {
            if (bodies.type(i) == BodyType.STATIC) {
                continue;
            }
            int id = bodies.id(i);
            int entity = FoxgloveProto.beginEntity(logTime, outlines.entityId(id), into);
            FoxgloveProto.metadata(FoxgloveProto.ROLE_KEY, roles.of(simulation, id, bodies.tags(i)), into);
            rotations.angle(id, bodies.angle(i));
            outlines.line(id, bodies.shape(i), FoxgloveProto.BODY_COLOR, bodies.x(i), bodies.y(i), rotations, into);
            into.endMessage(entity);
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
    private void deletions(long logTime, int nowCount, ProtoBuffer into) {
        int j = 0;
        for (int i = 0; i < shownCount; i++) {
            int id = shown[i];
            while (j < nowCount && now[j] < id) {
                j++;
            }
            if (j < nowCount && now[j] == id) {
                continue;
            }
            int deletion = into.beginMessage(SceneUpdate.DELETIONS_FIELD_NUMBER);
            FoxgloveProto.timestamp(SceneEntityDeletion.TIMESTAMP_FIELD_NUMBER, logTime, into);
            into.uint64(SceneEntityDeletion.TYPE_FIELD_NUMBER, SceneEntityDeletion.Type.MATCHING_ID_VALUE);
            into.utf8(SceneEntityDeletion.ID_FIELD_NUMBER, outlines.entityId(id));
            into.endMessage(deletion);
        }
    }

    /** Every connector (the tow rope) as a segment between its world anchors. */
    private static void connectors(long logTime, BodyStates bodies, ProtoBuffer into) {
        int entity = beginSegments(logTime, CONNECTORS, into);
        int line = beginLineList(into);
        for (int c = 0, n = bodies.connectorCount(); c < n; c++) {
            FoxgloveProto.point(LinePrimitive.POINTS_FIELD_NUMBER, bodies.connectorAnchorAx(c),
                    bodies.connectorAnchorAy(c), into);
            FoxgloveProto.point(LinePrimitive.POINTS_FIELD_NUMBER, bodies.connectorAnchorBx(c),
                    bodies.connectorAnchorBy(c), into);
        }
        FoxgloveProto.color(LinePrimitive.COLOR_FIELD_NUMBER, FoxgloveProto.ROPE_COLOR, into);
        into.endMessage(line);
        into.endMessage(entity);
    }

    /** Every joint as a segment between its anchors, with a small cross at the anchor on body B. */
    private static void joints(long logTime, BodyStates bodies, ProtoBuffer into) {
        int entity = beginSegments(logTime, JOINTS, into);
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
        FoxgloveProto.color(LinePrimitive.COLOR_FIELD_NUMBER, FoxgloveProto.JOINT_COLOR, into);
        into.endMessage(line);
        into.endMessage(entity);
    }

    /** An entity whose id is also its role ({@code connectors}, {@code joints}). */
    private static int beginSegments(long logTime, byte[] name, ProtoBuffer into) {
        int entity = FoxgloveProto.beginEntity(logTime, name, into);
        FoxgloveProto.metadata(FoxgloveProto.ROLE_KEY, name, into);
        return entity;
    }

    /** A line list in world coordinates (identity pose), up to its points. */
    private static int beginLineList(ProtoBuffer into) {
        int line = into.beginMessage(SceneEntity.LINES_FIELD_NUMBER);
        into.uint64(LinePrimitive.TYPE_FIELD_NUMBER, LinePrimitive.Type.LINE_LIST_VALUE);
        FoxgloveProto.pose(LinePrimitive.POSE_FIELD_NUMBER, 0.0, 0.0, 0.0, 1.0, into);
        into.dbl(LinePrimitive.THICKNESS_FIELD_NUMBER, SEGMENT_THICKNESS);
        return line;
    }

    private static void point(double x, double y, ProtoBuffer into) {
        FoxgloveProto.point(LinePrimitive.POINTS_FIELD_NUMBER, x, y, into);
    }
}
