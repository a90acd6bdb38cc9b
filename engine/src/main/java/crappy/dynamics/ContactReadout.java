package crappy.dynamics;

import java.util.ArrayList;
import java.util.List;

/**
 * Copies the contacts of the last iteration out of the {@link ContactSet} as {@link ContactPoint}
 * values or into a reused {@link ContactPoints}, for recording and display. It reads only what
 * every contact solver has after a step (the pair, the narrow phase's point, normal and
 * separation, and the accumulated impulses), never the solver's scratch values, and runs only
 * when asked: an update that nobody reads contacts from allocates nothing here, nor does one
 * whose reader keeps a {@link ContactPoints}.
 *
 * <p>Deterministic because the set is in pair (id) order and each pair's points in the narrow
 * phase's order.
 */
final class ContactReadout {
    private ContactReadout() {
    }

    static List<ContactPoint> points(ContactSet set) {
        ContactPoints read = new ContactPoints();
        read(set, read);
        List<ContactPoint> points = new ArrayList<>(read.count());
        for (int i = 0; i < read.count(); i++) {
            points.add(read.point(i));
        }
        return List.copyOf(points);
    }

    /** The same points into {@code into} (emptied first), allocating nothing once it has grown. */
    static void read(ContactSet set, ContactPoints into) {
        into.clear();
        for (int k = 0; k < set.count; k++) {
            int base = k * ContactSet.STRIDE;
            double nx = set.data[base + ContactSet.NORMAL_X];
            double ny = set.data[base + ContactSet.NORMAL_Y];
            int a = set.bodyA[k].id();
            int b = set.bodyB[k].id();
            for (int i = 0; i < set.pointCount[k]; i++) {
                int p = ContactSet.point(k, i);
                int q = k * ContactSet.MAX_POINTS + i;
                into.add(a, b, set.worldX[q], set.worldY[q], nx, ny, set.data[p + ContactSet.SEPARATION],
                        set.data[p + ContactSet.NORMAL_IMPULSE], set.data[p + ContactSet.TANGENT_IMPULSE]);
            }
        }
    }
}
