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
        for (int i = 0, n = points.count(); i < n; i++) {
            int mark = into.beginMessage(Contacts.POINTS_FIELD_NUMBER);
            into.uint64(Contact.BODY_A_FIELD_NUMBER, points.bodyA(i));
            into.utf8(Contact.ROLE_A_FIELD_NUMBER, role(points.bodyA(i), bodies, roles, simulation));
            into.uint64(Contact.BODY_B_FIELD_NUMBER, points.bodyB(i));
            into.utf8(Contact.ROLE_B_FIELD_NUMBER, role(points.bodyB(i), bodies, roles, simulation));
            into.dbl(Contact.X_FIELD_NUMBER, points.x(i));
            into.dbl(Contact.Y_FIELD_NUMBER, points.y(i));
            into.dbl(Contact.NORMAL_X_FIELD_NUMBER, points.normalX(i));
            into.dbl(Contact.NORMAL_Y_FIELD_NUMBER, points.normalY(i));
            into.dbl(Contact.SEPARATION_FIELD_NUMBER, points.separation(i));
            into.dbl(Contact.NORMAL_IMPULSE_FIELD_NUMBER, points.normalImpulse(i));
            into.dbl(Contact.TANGENT_IMPULSE_FIELD_NUMBER, points.tangentImpulse(i));
            into.endMessage(mark);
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
