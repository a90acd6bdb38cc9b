package crappy.dynamics;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * The joints of one world (docs/joints.md): their registry (ids in creation order, an id-ordered
 * list) and the joint stage of every iteration, run after the contacts: prepare every active joint,
 * warm-start it from the impulses of the last iteration, {@code velocityPasses} velocity passes
 * over all joints, then {@code positionPasses} position passes (at least one, since a rigid joint
 * is held by them alone), whose displacement of each body becomes velocity ({@link JointBodies}).
 *
 * <p>Deterministic because joints are solved in id order, and each pass visits every joint once.
 */
public final class Joints {
    private final ArrayList<Joint> joints = new ArrayList<>();
    private final List<Joint> view = Collections.unmodifiableList(joints);
    private final Object idLock = new Object();
    private int nextJointId;
    /** The last iteration's length, so a warm start after a change of deltaT is scaled to the new one. */
    private double lastH;
    private final JointBodies moved = new JointBodies();

    /** Creates a joint with the next id; its world anchors are fixed to the bodies as they are now. */
    public Joint create(JointDef def) {
        Checks.notNull("joint definition", def);
        synchronized (idLock) {
            return instantiate(nextJointId++, def);
        }
    }

    /** As {@link #create}, with id {@code id}, skipping the ids below it (for rebuilding a captured world). */
    public Joint createWithId(int id, JointDef def) {
        Checks.notNull("joint definition", def);
        synchronized (idLock) {
            if (id < nextJointId) {
                throw new IllegalArgumentException("joint id " + id + " is already given out: the next free joint id is "
                        + nextJointId);
            }
            nextJointId = id + 1;
            return instantiate(id, def);
        }
    }

    private static Joint instantiate(int id, JointDef def) {
        if (def.bodyA().owner != def.bodyB().owner) {
            throw new IllegalArgumentException(def.bodyA() + " and " + def.bodyB() + " belong to different worlds");
        }
        if (def instanceof RevoluteJointDef r) {
            return new RevoluteJoint(id, r);
        }
        if (def instanceof DistanceJointDef d) {
            return new DistanceJoint(id, d);
        }
        return new WeldJoint(id, (WeldJointDef) def);
    }

    /** Joints in the world, in id order (read-only, live). */
    public List<Joint> joints() {
        return view;
    }

    /**
     * Puts a created joint into the world and updates both bodies' cannot-collide sets; false (and
     * nothing done) when either body is no longer in the world.
     */
    public boolean insert(Joint joint) {
        if (joint.inWorld) {
            return true;
        }
        if (!joint.bodyA.inWorld || !joint.bodyB.inWorld) {
            return false;
        }
        joint.inWorld = true;
        joint.bodyA.wake();
        joint.bodyB.wake();
        joints.add(insertionIndex(joint.id()), joint);
        attach(joint.bodyA, joint);
        attach(joint.bodyB, joint);
        return true;
    }

    /** Takes a joint out; false when it was not in. */
    public boolean remove(Joint joint) {
        if (!joint.inWorld) {
            return false;
        }
        joint.inWorld = false;
        joint.bodyA.wake();
        joint.bodyB.wake();
        joints.remove(joint);
        joint.bodyA.joints.remove(joint);
        joint.bodyA.connectorsChanged();
        joint.bodyB.joints.remove(joint);
        joint.bodyB.connectorsChanged();
        return true;
    }

    /** Takes out every joint attached to {@code body}, highest id first (before the body leaves the world). */
    public void removeAttachedTo(Body body) {
        while (!body.joints.isEmpty()) {
            remove(body.joints.get(body.joints.size() - 1));
        }
    }

    private static void attach(Body body, Joint joint) {
        int i = 0;
        while (i < body.joints.size() && body.joints.get(i).id() < joint.id()) {
            i++;
        }
        body.joints.add(i, joint);
        body.connectorsChanged();
    }

    private int insertionIndex(int id) {
        int lo = 0;
        int hi = joints.size();
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (joints.get(mid).id() < id) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    /**
     * The joint stage of one iteration of length {@code h}. Reads the joints and their bodies' poses
     * and velocities; writes the bodies' velocities (impulses), poses (correction) and the joints'
     * accumulated impulses. Costs nothing without joints.
     */
    public void solve(double h, int velocityPasses, int positionPasses) {
        int n = joints.size();
        if (n == 0) {
            return;
        }
        double ratio = lastH > 0.0 ? h / lastH : 1.0;
        lastH = h;
        for (int i = 0; i < n; i++) {
            Joint j = joints.get(i);
            if (j.active()) {
                moved.add(j.bodyA, h);
                moved.add(j.bodyB, h);
            }
        }
        for (int i = 0; i < n; i++) {
            Joint j = joints.get(i);
            if (j.active()) {
                j.prepare(h);
                j.warmStart(ratio);
            }
        }
        for (int pass = 0; pass < velocityPasses; pass++) {
            for (int i = 0; i < n; i++) {
                Joint j = joints.get(i);
                if (j.active()) {
                    j.solveVelocity(h);
                }
            }
        }
        for (int i = 0; i < n; i++) {
            Joint j = joints.get(i);
            if (j.active()) {
                j.prepareCorrection(moved);
            }
        }
        for (int pass = 0, passes = Math.max(1, positionPasses); pass < passes; pass++) {
            for (int i = 0; i < n; i++) {
                Joint j = joints.get(i);
                if (j.active()) {
                    j.solvePosition(h);
                }
            }
        }
        moved.finish(h);
    }

    /** Everything needed to put the joints back exactly as they are now. */
    public JointsState capture() {
        List<JointState> states = new ArrayList<>(joints.size());
        for (Joint j : joints) {
            states.add(new JointState(j, j.impulses()));
        }
        synchronized (idLock) {
            return new JointsState(states, nextJointId, lastH);
        }
    }

    /**
     * Puts back a captured state: exactly its joints, with their impulses, are in the world after
     * (the same objects). Call after the bodies are back, so every joint finds its bodies in the world.
     */
    public void restore(JointsState state) {
        for (Joint j : new ArrayList<>(joints)) {
            remove(j);
        }
        for (JointState s : state.joints()) {
            insert(s.joint());
            s.joint().setImpulses(s.impulses());
        }
        synchronized (idLock) {
            nextJointId = state.nextJointId();
        }
        lastH = state.lastH();
    }
}
