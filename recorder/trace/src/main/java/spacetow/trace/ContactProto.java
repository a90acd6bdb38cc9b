package spacetow.trace;

import crappy.dynamics.ContactPoints;
import crappy.world.BodyStates;
import java.util.ArrayList;
import java.util.List;
import spacetow.trace.proto.Contact;
import spacetow.trace.proto.Contacts;

/**
 * The {@code /contacts} message (spacetow.Contacts, contacts.proto) both ways: written from the
 * engine's contact points with the bodies named as {@code /state} names them, read back into
 * {@link ContactRecord}s whose doubles keep their bits.
 */
final class ContactProto {
    private ContactProto() {
    }

    /**
     * Encodes the contacts into {@code into} (cleared first) as the generated {@code Contacts}
     * would serialise them, each body's role found in {@code bodies} (the world just stepped, in id
     * order); a body that left mid-update has an empty role, as it has no tags to name it by.
     */
    static void encode(long update, ContactPoints points, BodyStates bodies, RoleBytes roles,
            Simulation simulation, ProtoBuffer into) {
        into.clear();
        into.uint64(Contacts.UPDATE_FIELD_NUMBER, update);
        // Consecutive points mostly belong to one pair of bodies: their roles are looked up once per pair.
        int lastA = -1;
        int lastB = -1;
        byte[] roleA = NO_ROLE;
        byte[] roleB = NO_ROLE;
        for (int i = 0, n = points.count(); i < n; i++) {
            int a = points.bodyA(i);
            int b = points.bodyB(i);
            if (a != lastA) {
                roleA = role(a, bodies, roles, simulation);
                lastA = a;
            }
            if (b != lastB) {
                roleB = role(b, bodies, roles, simulation);
                lastB = b;
            }
            double x = points.x(i);
            double y = points.y(i);
            double normalX = points.normalX(i);
            double normalY = points.normalY(i);
            double separation = points.separation(i);
            double normalImpulse = points.normalImpulse(i);
            double tangentImpulse = points.tangentImpulse(i);
            // The point's length first, so that nothing written moves to make room for it; one capacity check per point.
            int point = ProtoBuffer.uint64Size(a) + FoxgloveProto.utf8Size(roleA) + ProtoBuffer.uint64Size(b)
                    + FoxgloveProto.utf8Size(roleB) + ProtoBuffer.doubleSize(x) + ProtoBuffer.doubleSize(y)
                    + ProtoBuffer.doubleSize(normalX) + ProtoBuffer.doubleSize(normalY)
                    + ProtoBuffer.doubleSize(separation) + ProtoBuffer.doubleSize(normalImpulse)
                    + ProtoBuffer.doubleSize(tangentImpulse);
            byte[] out = into.room(ProtoBuffer.fieldSize(point));
            int p = Wire.lengthPrefix(out, into.size(), Contacts.POINTS_FIELD_NUMBER, point);
            p = Wire.uint64(out, p, Contact.BODY_A_FIELD_NUMBER, a);
            p = Wire.utf8(out, p, Contact.ROLE_A_FIELD_NUMBER, roleA);
            p = Wire.uint64(out, p, Contact.BODY_B_FIELD_NUMBER, b);
            p = Wire.utf8(out, p, Contact.ROLE_B_FIELD_NUMBER, roleB);
            p = Wire.dbl(out, p, Contact.X_FIELD_NUMBER, x);
            p = Wire.dbl(out, p, Contact.Y_FIELD_NUMBER, y);
            p = Wire.dbl(out, p, Contact.NORMAL_X_FIELD_NUMBER, normalX);
            p = Wire.dbl(out, p, Contact.NORMAL_Y_FIELD_NUMBER, normalY);
            p = Wire.dbl(out, p, Contact.SEPARATION_FIELD_NUMBER, separation);
            p = Wire.dbl(out, p, Contact.NORMAL_IMPULSE_FIELD_NUMBER, normalImpulse);
            into.advanceTo(Wire.dbl(out, p, Contact.TANGENT_IMPULSE_FIELD_NUMBER, tangentImpulse));
        }
    }

    private static final byte[] NO_ROLE = new byte[0];

    /** The role of body {@code id}, looked up by binary search in the id-ordered read-out. */
    private static byte[] role(int id, BodyStates bodies, RoleBytes roles, Simulation simulation) {
        int low = 0;
        int high = bodies.bodyCount() - 1;
        while (low <= high) {
            int mid = (low + high) >>> 1;
            int at = bodies.id(mid);
            if (at < id) {
                low = mid + 1;
            } else if (at > id) {
                high = mid - 1;
            } else {
                return roles.of(simulation, id, bodies.tags(mid));
            }
        }
        return NO_ROLE;
    }

    static List<ContactRecord> decode(Contacts message) {
        List<ContactRecord> records = new ArrayList<>(message.getPointsCount());
        for (Contact c : message.getPointsList()) {
            records.add(new ContactRecord(c.getBodyA(), c.getRoleA(), c.getBodyB(), c.getRoleB(), new double[] {
                c.getX(), c.getY(), c.getNormalX(), c.getNormalY(), c.getSeparation(), c.getNormalImpulse(),
                c.getTangentImpulse()}));
        }
        return records;
    }
}
