package spacetow.trace.diff;

import java.util.List;
import spacetow.trace.ContactField;
import spacetow.trace.ContactRecord;
import spacetow.trace.diff.Difference.Kind;

/**
 * The first contact point that differs between two traces recorded with contacts: the first
 * update, in update order, where the points differ in number, in their bodies or in any value's
 * bits, and there the first point in pair order and its first value in the order of contacts.proto.
 * Contacts are compared by their bits only (exact mode), as keyframes are: under a tolerance a
 * run whose states match may still have contacts whose last bits differ.
 */
final class ContactComparison {
    private ContactComparison() {
    }

    /**
     * The first difference between the contact points two traces recorded at update {@code k}
     * (at {@code time} seconds), or null when they match or either recorded none there.
     */
    static Difference compare(long k, double time, List<ContactRecord> e, List<ContactRecord> a) {
        if (e == null || a == null) {
            return null;
        }
        for (int i = 0; i < Math.min(e.size(), a.size()); i++) {
            ContactRecord ce = e.get(i);
            ContactRecord ca = a.get(i);
            String name = "contact #" + i;
            if (ce.bodyA() != ca.bodyA() || ce.bodyB() != ca.bodyB()) {
                return Difference.of(Kind.CONTACT, k, time, ce.bodies(), name + " bodies", ce.bodies(), ca.bodies());
            }
            for (ContactField field : ContactField.values()) {
                double ev = ce.value(field);
                double av = ca.value(field);
                if (Double.doubleToRawLongBits(ev) != Double.doubleToRawLongBits(av)) {
                    return new Difference(Kind.CONTACT, k, time, ce.bodies(), name + " " + field.key(),
                            Numbers.decimal(ev), Numbers.decimal(av), Numbers.hex(ev), Numbers.hex(av),
                            Tolerance.error(ev, av));
                }
            }
        }
        if (e.size() != a.size()) {
            return Difference.of(Kind.CONTACT, k, time, "", "contact count", e.size() + " points", a.size() + " points");
        }
        return null;
    }
}
