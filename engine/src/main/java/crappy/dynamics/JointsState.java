package crappy.dynamics;

import java.util.List;

/**
 * A captured {@link Joints}: the joints in the world in id order with their impulses, the next
 * joint id, and the last iteration's length (which scales the next warm start). Immutable.
 */
public record JointsState(List<JointState> joints, int nextJointId, double lastH) {
    /** No joints: the state of a world that never had any. */
    public static final JointsState EMPTY = new JointsState(List.of(), 0, 0.0);

    public JointsState {
        joints = List.copyOf(joints);
    }
}
