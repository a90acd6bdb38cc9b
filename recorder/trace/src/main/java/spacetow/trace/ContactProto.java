package spacetow.trace;

import crappy.dynamics.ContactPoint;
import crappy.world.BodySnapshot;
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

    static byte[] encode(long update, List<ContactPoint> points, Simulation simulation) {
        Contacts.Builder message = Contacts.newBuilder().setUpdate(update);
        for (ContactPoint p : points) {
            message.addPoints(Contact.newBuilder()
                    .setBodyA(p.bodyA()).setRoleA(role(p.bodyA(), simulation))
                    .setBodyB(p.bodyB()).setRoleB(role(p.bodyB(), simulation))
                    .setX(p.x()).setY(p.y()).setNormalX(p.normalX()).setNormalY(p.normalY())
                    .setSeparation(p.separation()).setNormalImpulse(p.normalImpulse())
                    .setTangentImpulse(p.tangentImpulse()));
        }
        return message.build().toByteArray();
    }

    /** The role of body {@code id} in the world just stepped (a body that left mid-update keeps its id only). */
    private static String role(int id, Simulation simulation) {
        BodySnapshot body = simulation.snapshot().body(id);
        return body == null ? "" : simulation.role(id, body.tags());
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
