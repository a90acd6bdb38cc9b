package spacetow.trace;

import java.util.List;

/**
 * One {@code /state} message: the state after update {@code update} (1 = after the first update),
 * its state hash, and every dynamic and kinematic body in id order.
 */
public record StateRecord(long update, long hash, List<BodyRow> bodies) {
    public StateRecord {
        bodies = List.copyOf(bodies);
    }

    /** The row of body {@code id}, or null. */
    public BodyRow body(int id) {
        for (BodyRow row : bodies) {
            if (row.id() == id) {
                return row;
            }
        }
        return null;
    }
}
