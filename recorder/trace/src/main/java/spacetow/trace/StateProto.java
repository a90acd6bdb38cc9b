package spacetow.trace;

import crappy.dynamics.BodyType;
import crappy.dynamics.JointKind;
import crappy.world.BodyStates;
import java.nio.charset.StandardCharsets;
import java.util.Locale;
import spacetow.trace.proto.Body;
import spacetow.trace.proto.Joint;
import spacetow.trace.proto.State;

/**
 * A {@code /state} message ({@code spacetow.State}) encoded by hand from the read-out of the
 * world's bodies, as the generated code would serialise it (proto3's implicit presence: a zero
 * id or type, an empty role and a double whose bits are all zero are left out). It is written
 * every update, so each body is written with its length worked out first, from the fields that
 * are present, then its tag, length and values straight into room made once per body
 * ({@link Wire}), the doubles as one 8-byte store each: no per-field bounds check, and no moving
 * of a body whose length turned out longer than the byte reserved for it.
 */
final class StateProto {
    /** Each joint kind's name in {@code /state}, lower case, by ordinal: encoded once. */
    private static final byte[][] JOINT_KINDS = jointKinds();

    private StateProto() {
    }

    /** The state after {@code update} with {@code hash}: every moving body of {@code bodies}, then every joint, into {@code out} (cleared first). */
    static void encode(long update, long hash, BodyStates bodies, RoleBytes roles, Simulation simulation,
            ProtoBuffer out) {
        out.clear();
        out.uint64(State.UPDATE_FIELD_NUMBER, update);
        out.fixed64(State.HASH_FIELD_NUMBER, hash);
        for (int i = 0, n = bodies.bodyCount(); i < n; i++) {
            BodyType type = bodies.type(i);
            if (type != BodyType.STATIC) {
                int id = bodies.id(i);
                body(id, roles.of(simulation, id, bodies.tags(i)), ProtobufTraceWriter.typeNumber(type), bodies, i, out);
            }
        }
        for (int j = 0, n = bodies.jointCount(); j < n; j++) {
            int mark = out.beginMessage(State.JOINTS_FIELD_NUMBER);
            out.uint64(Joint.ID_FIELD_NUMBER, bodies.jointId(j));
            out.utf8(Joint.KIND_FIELD_NUMBER, JOINT_KINDS[bodies.jointKind(j).ordinal()]);
            out.uint64(Joint.BODY_A_FIELD_NUMBER, bodies.jointBodyA(j));
            out.uint64(Joint.BODY_B_FIELD_NUMBER, bodies.jointBodyB(j));
            out.dbl(Joint.ANCHOR_AX_FIELD_NUMBER, bodies.jointAnchorAx(j));
            out.dbl(Joint.ANCHOR_AY_FIELD_NUMBER, bodies.jointAnchorAy(j));
            out.dbl(Joint.ANCHOR_BX_FIELD_NUMBER, bodies.jointAnchorBx(j));
            out.dbl(Joint.ANCHOR_BY_FIELD_NUMBER, bodies.jointAnchorBy(j));
            out.endMessage(mark);
        }
    }

    /** One {@code bodies} entry: body {@code i} of {@code b}, with its role's bytes and its type's number. */
    private static void body(int id, byte[] role, int type, BodyStates b, int i, ProtoBuffer out) {
        double x = b.x(i);
        double y = b.y(i);
        double angle = b.angle(i);
        double vx = b.vx(i);
        double vy = b.vy(i);
        double w = b.w(i);
        int length = ProtoBuffer.uint64Size(id) + (role.length != 0 ? ProtoBuffer.fieldSize(role.length) : 0)
                + ProtoBuffer.uint64Size(type) + ProtoBuffer.doubleSize(x) + ProtoBuffer.doubleSize(y)
                + ProtoBuffer.doubleSize(angle) + ProtoBuffer.doubleSize(vx) + ProtoBuffer.doubleSize(vy)
                + ProtoBuffer.doubleSize(w);
        byte[] bytes = out.room(ProtoBuffer.fieldSize(length));
        int p = Wire.lengthPrefix(bytes, out.size(), State.BODIES_FIELD_NUMBER, length);
        p = Wire.uint64(bytes, p, Body.ID_FIELD_NUMBER, id);
        p = Wire.utf8(bytes, p, Body.ROLE_FIELD_NUMBER, role);
        p = Wire.uint64(bytes, p, Body.TYPE_FIELD_NUMBER, type);
        p = Wire.dbl(bytes, p, Body.X_FIELD_NUMBER, x);
        p = Wire.dbl(bytes, p, Body.Y_FIELD_NUMBER, y);
        p = Wire.dbl(bytes, p, Body.ANGLE_FIELD_NUMBER, angle);
        p = Wire.dbl(bytes, p, Body.VX_FIELD_NUMBER, vx);
        p = Wire.dbl(bytes, p, Body.VY_FIELD_NUMBER, vy);
        out.advanceTo(Wire.dbl(bytes, p, Body.ANGULAR_VELOCITY_FIELD_NUMBER, w));
    }

    private static byte[][] jointKinds() {
        JointKind[] kinds = JointKind.values();
        byte[][] names = new byte[kinds.length][];
        for (JointKind kind : kinds) {
            names[kind.ordinal()] = kind.name().toLowerCase(Locale.ROOT).getBytes(StandardCharsets.UTF_8);
        }
        return names;
    }
}
