package spacetow.trace;

import crappy.dynamics.ContactPoint;
import crappy.math.DMath;
import foxglove.ArrowPrimitiveOuterClass.ArrowPrimitive;
import foxglove.ColorOuterClass.Color;
import foxglove.KeyValuePairOuterClass.KeyValuePair;
import foxglove.PoseOuterClass.Pose;
import foxglove.QuaternionOuterClass.Quaternion;
import foxglove.SceneEntityOuterClass.SceneEntity;
import foxglove.SceneUpdateOuterClass.SceneUpdate;
import foxglove.Vector3OuterClass.Vector3;
import java.util.List;

/**
 * The {@code /foxglove/contacts} channel: per update one {@code foxglove.SceneUpdate} whose single
 * entity {@code contacts} holds an arrow per contact point, from the point along the normal (from
 * the lower-id body to the other). Points that are touching (separation at or below zero) are red,
 * speculative ones grey. The entity keeps its id from update to update, so each message replaces
 * the last one's arrows, and an update without contacts clears them. Only for viewing.
 */
final class FoxgloveContacts {
    static final String ENTITY = "contacts";
    /** Arrow size in metres: long enough to see at a level's scale, the same for every point. */
    private static final double SHAFT_LENGTH = 0.25;
    private static final double SHAFT_DIAMETER = 0.02;
    private static final double HEAD_LENGTH = 0.08;
    private static final double HEAD_DIAMETER = 0.06;
    private static final Color TOUCHING = Color.newBuilder().setR(1.0).setG(0.2).setB(0.2).setA(1.0).build();
    private static final Color SPECULATIVE = Color.newBuilder().setR(0.6).setG(0.6).setB(0.6).setA(0.8).build();

    private FoxgloveContacts() {
    }

    static byte[] arrows(long logTime, long update, List<ContactPoint> points) {
        SceneEntity.Builder entity = SceneEntity.newBuilder().setTimestamp(FoxgloveProto.timestamp(logTime))
                .setFrameId(FoxgloveProto.WORLD_FRAME).setId(ENTITY)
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
