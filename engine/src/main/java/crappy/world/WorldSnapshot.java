package crappy.world;

import java.util.List;

/**
 * The world as it was at the end of one update: immutable, so a renderer or recorder on another
 * thread reads a consistent state without locking the simulation (per-collection locks would let a
 * renderer see one collection already updated and another not, a picture that flickers).
 *
 * @param updateCount completed updates when this was taken
 * @param time simulated seconds at that point
 * @param stateHash the {@link StateHash} of that state
 * @param bodies every body, in id order
 * @param connectors every connector, in id order
 * @param joints every joint, in id order
 */
public record WorldSnapshot(long updateCount, double time, long stateHash, List<BodySnapshot> bodies,
        List<ConnectorSnapshot> connectors, List<JointSnapshot> joints) {
    public WorldSnapshot {
        bodies = List.copyOf(bodies);
        connectors = List.copyOf(connectors);
        joints = List.copyOf(joints);
    }

    /** The body with {@code id}, or null when none (binary search: bodies are in id order). */
    public BodySnapshot body(int id) {
        int index = IdOrder.indexOf(bodies, BodySnapshot::id, id);
        return index < 0 ? null : bodies.get(index);
    }
}
