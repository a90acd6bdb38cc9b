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
 * are present, then its tags (precomputed bytes), length and values in room reserved once per
 * body, the doubles as one 8-byte store each: no per-field bounds check, and no moving of a body
 * whose length turned out longer than the byte reserved for it.
 */
final class StateProto {
    private static final int BODIES = ProtoBuffer.oneByteTag(State.BODIES_FIELD_NUMBER, ProtoBuffer.LENGTH_DELIMITED);
    private static final int ID = ProtoBuffer.oneByteTag(Body.ID_FIELD_NUMBER, ProtoBuffer.VARINT);
    private static final int ROLE = ProtoBuffer.oneByteTag(Body.ROLE_FIELD_NUMBER, ProtoBuffer.LENGTH_DELIMITED);
    private static final int TYPE = ProtoBuffer.oneByteTag(Body.TYPE_FIELD_NUMBER, ProtoBuffer.VARINT);
    private static final int X = ProtoBuffer.oneByteTag(Body.X_FIELD_NUMBER, ProtoBuffer.FIXED64);
    private static final int Y = ProtoBuffer.oneByteTag(Body.Y_FIELD_NUMBER, ProtoBuffer.FIXED64);
    private static final int ANGLE = ProtoBuffer.oneByteTag(Body.ANGLE_FIELD_NUMBER, ProtoBuffer.FIXED64);
    private static final int VX = ProtoBuffer.oneByteTag(Body.VX_FIELD_NUMBER, ProtoBuffer.FIXED64);
    private static final int VY = ProtoBuffer.oneByteTag(Body.VY_FIELD_NUMBER, ProtoBuffer.FIXED64);
    private static final int W = ProtoBuffer.oneByteTag(Body.ANGULAR_VELOCITY_FIELD_NUMBER, ProtoBuffer.FIXED64);
    /** A present double field: its tag byte and 8 bytes. */
    private static final int DOUBLE_FIELD = 9;
    /** The most a body's tag and length take before its fields: a tag byte and a 5-byte length. */
    private static final int BODY_HEAD = 6;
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
        long x = Double.doubleToRawLongBits(b.x(i));
        long y = Double.doubleToRawLongBits(b.y(i));
        long angle = Double.doubleToRawLongBits(b.angle(i));
        long vx = Double.doubleToRawLongBits(b.vx(i));
        long vy = Double.doubleToRawLongBits(b.vy(i));
        long w = Double.doubleToRawLongBits(b.w(i));
        int length = (id != 0 ? 1 + ProtoBuffer.varintSize(id) : 0)
                + (role.length != 0 ? 1 + ProtoBuffer.varintSize(role.length) + role.length : 0)
                + (type != 0 ? 1 + ProtoBuffer.varintSize(type) : 0)
                + doubleSize(x) + doubleSize(y) + doubleSize(angle) + doubleSize(vx) + doubleSize(vy) + doubleSize(w);
        out.reserve(BODY_HEAD + length);
        out.putByte(BODIES);
        out.putVarint(length);
        if (id != 0) {
            out.putByte(ID);
            out.putVarint(id);
        }
        if (role.length != 0) {
            out.putByte(ROLE);
            out.putVarint(role.length);
            out.putBytes(role);
        }
        if (type != 0) {
            out.putByte(TYPE);
            out.putVarint(type);
        }
        putDouble(X, x, out);
        putDouble(Y, y, out);
        putDouble(ANGLE, angle, out);
        putDouble(VX, vx, out);
        putDouble(VY, vy, out);
        putDouble(W, w, out);
    }

    private static int doubleSize(long bits) {
        return bits != 0 ? DOUBLE_FIELD : 0;
    }

    private static void putDouble(int tag, long bits, ProtoBuffer out) {
        if (bits != 0) {
            out.putByte(tag);
            out.putRaw64(bits);
        }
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
