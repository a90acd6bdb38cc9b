package spacetow.trace;

import crappy.dynamics.ContactPoints;
import foxglove.ArrowPrimitiveOuterClass.ArrowPrimitive;
import foxglove.KeyValuePairOuterClass.KeyValuePair;
import foxglove.SceneEntityOuterClass.SceneEntity;

/**
 * The {@code /foxglove/contacts} channel: per update one {@code foxglove.SceneUpdate} whose single
 * entity {@code contacts} holds an arrow per contact point, from the point along the normal (from
 * the lower-id body to the other). Points that are touching (separation at or below zero) are red,
 * speculative ones grey. The entity keeps its id from update to update, so each message replaces
 * the last one's arrows, and an update without contacts clears them. Only for viewing. Encoded by
 * hand into the reused buffer, as the generated builders would serialise it: an arrow's fields
 * after its pose (sizes and colour) are the same for every touching or speculative point, encoded
 * once.
 */
final class FoxgloveContacts {
    static final String ENTITY = "contacts";
    private static final byte[] ENTITY_ID = FoxgloveProto.utf8(ENTITY);
    private static final byte[] UPDATE_KEY = FoxgloveProto.utf8("update");
    /** Arrow size in metres: long enough to see at a level's scale, the same for every point. */
    private static final double SHAFT_LENGTH = 0.25;
    private static final double SHAFT_DIAMETER = 0.02;
    private static final double HEAD_LENGTH = 0.08;
    private static final double HEAD_DIAMETER = 0.06;
    private static final byte[] TOUCHING = fieldsAfterPose(new double[] {1.0, 0.2, 0.2, 1.0});
    private static final byte[] SPECULATIVE = fieldsAfterPose(new double[] {0.6, 0.6, 0.6, 0.8});

    private FoxgloveContacts() {
    }

    /**
     * Encodes the update's arrows into {@code into} (cleared first); {@code text} is a reused
     * builder, {@code normals} keeps each point's rotation by its index.
     */
    static void arrows(long logTime, long update, ContactPoints points, Rotations normals, ProtoBuffer into,
            StringBuilder text) {
        into.clear();
        int entity = FoxgloveProto.beginEntity(logTime, ENTITY_ID, into);
        int pair = into.beginMessage(SceneEntity.METADATA_FIELD_NUMBER);
        into.utf8(KeyValuePair.KEY_FIELD_NUMBER, UPDATE_KEY);
        text.setLength(0);
        into.string(KeyValuePair.VALUE_FIELD_NUMBER, text.append(update));
        into.endMessage(pair);
        for (int i = 0, n = points.count(); i < n; i++) {
            // An arrow points along its pose's x axis: the pose sits at the point, turned to the normal about z.
            normals.direction(i, points.normalX(i), points.normalY(i));
            double x = points.x(i);
            double y = points.y(i);
            double qz = normals.z(i);
            double qw = normals.w(i);
            byte[] after = points.separation(i) <= 0.0 ? TOUCHING : SPECULATIVE;
            int arrow = ProtoBuffer.fieldSize(FoxgloveProto.poseSize(x, y, qz, qw)) + after.length;
            byte[] bytes = into.room(ProtoBuffer.fieldSize(arrow));
            int p = Wire.lengthPrefix(bytes, into.size(), SceneEntity.ARROWS_FIELD_NUMBER, arrow);
            p = FoxgloveProto.pose(bytes, p, ArrowPrimitive.POSE_FIELD_NUMBER, x, y, qz, qw);
            into.advanceTo(Wire.raw(bytes, p, after));
        }
        into.endMessage(entity);
    }

    /** Shaft and head sizes (fields 2 to 5) and the colour (6) of an arrow. */
    private static byte[] fieldsAfterPose(double[] color) {
        ProtoBuffer fields = new ProtoBuffer();
        fields.dbl(ArrowPrimitive.SHAFT_LENGTH_FIELD_NUMBER, SHAFT_LENGTH);
        fields.dbl(ArrowPrimitive.SHAFT_DIAMETER_FIELD_NUMBER, SHAFT_DIAMETER);
        fields.dbl(ArrowPrimitive.HEAD_LENGTH_FIELD_NUMBER, HEAD_LENGTH);
        fields.dbl(ArrowPrimitive.HEAD_DIAMETER_FIELD_NUMBER, HEAD_DIAMETER);
        FoxgloveProto.color(ArrowPrimitive.COLOR_FIELD_NUMBER, color, fields);
        return fields.toByteArray();
    }
}
