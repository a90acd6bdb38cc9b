package crappy.world;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.Connector;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.ContactPoint;
import crappy.dynamics.ContactPoints;
import crappy.dynamics.Contacts;
import crappy.dynamics.Dynamics;
import crappy.dynamics.Joint;
import crappy.dynamics.JointDef;
import java.util.ArrayList;
import java.util.List;

/**
 * A CRAPPY world: bodies, connectors and the deterministic update loop (docs/step-pipeline.md).
 *
 * <p>Threads. {@link #update()}, {@link #capture()}, {@link #restore}, the live lists and the
 * mutating methods of {@link Body} belong to one simulation thread. {@link #addBody},
 * {@link #removeBody}, {@link #addConnector} and {@link #removeConnector} may be called from any
 * thread: they are queued. Requests made on the simulation thread during an update (from callbacks)
 * are applied at the end of the current iteration; all others at the start of the next update, so
 * when a request made on another thread lands never depends on how far the update has got.
 * {@link #snapshot()} may be called from any thread.
 */
public final class World {
    private final Dynamics dynamics = new Dynamics();
    private final Contacts contacts = new Contacts();
    private final SnapshotPublisher publisher = new SnapshotPublisher();
    private final StateHasher hasher = new StateHasher();
    /** The bodies the current update may have changed: all that the hash and the snapshot re-read. */
    private final UpdatedBodies updated = new UpdatedBodies();
    private final Object queueLock = new Object();
    private ArrayList<PendingChange> queued = new ArrayList<>();
    private ArrayList<PendingChange> draining = new ArrayList<>();
    /** Requests made by callbacks during the current update, applied after each iteration. */
    private final ArrayList<PendingChange> duringUpdate = new ArrayList<>();
    private volatile Thread updatingThread;
    private WorldConfig config;
    private WorldConfig active;
    private long updateCount;
    private double timeBase;
    private long timeBaseCount;
    private double timeDeltaT;
    private long stateHash;
    /** The non-finite value that stopped an update; further updates are refused until a restore. */
    private NonFiniteStateException failure;

    /** A world with the static defaults ({@link WorldConfig#DEFAULT}). */
    public World() {
        this(WorldConfig.DEFAULT);
    }

    public World(WorldConfig config) {
        this.config = requireConfig(config);
        this.timeDeltaT = config.deltaT();
        this.stateHash = StateHash.of(0, dynamics.bodies(), dynamics.joints().joints());
        publishSnapshot();
    }

    private static WorldConfig requireConfig(WorldConfig config) {
        if (config == null) {
            throw new IllegalArgumentException("world config must not be null");
        }
        return config;
    }

    // ---- configuration and clock ----

    /** This world's own parameters, used by {@link #update()}. */
    public WorldConfig config() {
        return config;
    }

    public void setConfig(WorldConfig newConfig) {
        requireNotUpdating("setConfig");
        config = requireConfig(newConfig);
    }

    /**
     * Stage skipping, on by default: see {@link Dynamics#setStageSkipping}. Turning it off exists only
     * to measure what the skipping saves; results are bit-identical either way.
     */
    public void setStageSkipping(boolean enabled) {
        requireNotUpdating("setStageSkipping");
        dynamics.setStageSkipping(enabled);
    }

    /** Completed updates. */
    public long updateCount() {
        return updateCount;
    }

    /** Simulated seconds: n · deltaT while deltaT stays the same (no accumulated rounding). */
    public double time() {
        return timeBase + (updateCount - timeBaseCount) * timeDeltaT;
    }

    /** The {@link StateHash} of the current state (after the last update). */
    public long stateHash() {
        return stateHash;
    }

    // ---- queued changes ----

    /** Creates a body now (its id is the next in creation order); it joins the world at the next apply point. */
    public Body addBody(BodyDef def) {
        Body body = dynamics.createBody(def);
        enqueue(new PendingChange.AddBody(body));
        return body;
    }

    /**
     * As {@link #addBody}, with id {@code id}: for rebuilding a captured state in a new world, whose
     * bodies must carry their captured ids before {@link #restore}. The ids from the next one up to
     * {@code id} are skipped (in the captured world they belonged to bodies that have left it) and
     * never given out; the restore then sets the next id to the captured one. Create the bodies in
     * ascending id order: an id already given out is rejected with a message naming it.
     */
    public Body addBodyWithId(int id, BodyDef def) {
        Body body = dynamics.createBodyWithId(id, def);
        enqueue(new PendingChange.AddBody(body));
        return body;
    }

    /**
     * Queues the removal of {@code body} and of every connector attached to it; its
     * {@link crappy.dynamics.BodyCallbacks#removedFromWorld()} fires when it is applied. Removing a
     * body twice, or one already removed, is harmless.
     */
    public void removeBody(Body body) {
        requireOwnBody(body);
        enqueue(new PendingChange.RemoveBody(body));
    }

    /**
     * Creates a connector now (its id is the next in creation order); it joins the world at the next
     * apply point, where an implicit natural length is measured, unless one of its bodies has left
     * the world by then, in which case it is dropped.
     */
    public Connector addConnector(ConnectorDef def) {
        Connector connector = dynamics.createConnector(def);
        enqueue(new PendingChange.AddConnector(connector));
        return connector;
    }

    /** As {@link #addConnector}, with id {@code id}, for rebuilding a captured state as {@link #addBodyWithId} does. */
    public Connector addConnectorWithId(int id, ConnectorDef def) {
        Connector connector = dynamics.createConnectorWithId(id, def);
        enqueue(new PendingChange.AddConnector(connector));
        return connector;
    }

    /** Queues the removal of {@code connector}; removing it twice is harmless. */
    public void removeConnector(Connector connector) {
        if (connector == null) {
            throw new IllegalArgumentException("connector must not be null");
        }
        requireOwnBody(connector.bodyA());
        enqueue(new PendingChange.RemoveConnector(connector));
    }

    /**
     * Creates a joint now (its id is the next in creation order), its world anchors fixed to the
     * bodies where they are now; it joins the world at the next apply point, unless one of its
     * bodies has left the world by then, in which case it is dropped (docs/joints.md).
     */
    public Joint addJoint(JointDef def) {
        if (def == null) {
            throw new IllegalArgumentException("joint definition must not be null");
        }
        requireOwnBody(def.bodyA());
        requireOwnBody(def.bodyB());
        Joint joint = dynamics.joints().create(def);
        enqueue(new PendingChange.AddJoint(joint));
        return joint;
    }

    /** As {@link #addJoint}, with id {@code id}, for rebuilding a captured state as {@link #addBodyWithId} does. */
    public Joint addJointWithId(int id, JointDef def) {
        if (def == null) {
            throw new IllegalArgumentException("joint definition must not be null");
        }
        requireOwnBody(def.bodyA());
        requireOwnBody(def.bodyB());
        Joint joint = dynamics.joints().createWithId(id, def);
        enqueue(new PendingChange.AddJoint(joint));
        return joint;
    }

    /** Queues the removal of {@code joint}; removing it twice is harmless. */
    public void removeJoint(Joint joint) {
        if (joint == null) {
            throw new IllegalArgumentException("joint must not be null");
        }
        requireOwnBody(joint.bodyA());
        enqueue(new PendingChange.RemoveJoint(joint));
    }

    private void requireOwnBody(Body body) {
        if (body == null) {
            throw new IllegalArgumentException("body must not be null");
        }
        if (!dynamics.owns(body)) {
            throw new IllegalArgumentException(body + " belongs to a different world");
        }
    }

    private void enqueue(PendingChange change) {
        if (Thread.currentThread() == updatingThread) {
            duringUpdate.add(change);
        } else {
            synchronized (queueLock) {
                queued.add(change);
            }
        }
    }

    // ---- live state (simulation thread) ----

    /** Bodies in the world, in id order: live and read-only; for the simulation thread. */
    public List<Body> bodies() {
        return dynamics.bodies();
    }

    /**
     * The body with {@code id} that is in the world now (binary search: bodies are in id order).
     * A stale id (never added, or removed) is rejected with a message naming it.
     */
    public Body body(int id) {
        List<Body> bodies = dynamics.bodies();
        int index = IdOrder.indexOf(bodies, Body::id, id);
        if (index >= 0) {
            return bodies.get(index);
        }
        throw new IllegalArgumentException("no body with id " + id + " is in the world after update " + updateCount);
    }

    /** Connectors in the world, in id order: live and read-only; for the simulation thread. */
    public List<Connector> connectors() {
        return dynamics.connectors();
    }

    /**
     * The contact points of the last iteration of the last update, in pair (id) order, each with
     * its two bodies, point, normal, separation and the impulses it received: a read-only copy for
     * the simulation thread, empty before the first update and after a {@link #restore}.
     */
    public List<ContactPoint> contactPoints() {
        return contacts.points();
    }

    /**
     * The points {@link #contactPoints()} returns, copied into {@code into} without building a list
     * or a record per point: for readers that visit every update; for the simulation thread.
     */
    public void readContactPoints(ContactPoints into) {
        contacts.readPoints(into);
    }

    /** Joints in the world, in id order: live and read-only; for the simulation thread. */
    public List<Joint> joints() {
        return dynamics.joints().joints();
    }

    /** The state published at the end of the last update; safe on any thread. */
    public WorldSnapshot snapshot() {
        return publisher.latest();
    }

    /**
     * Copies the moving state of the state {@link #snapshot()} returns into {@code into}, without
     * building a snapshot: for readers that visit every update; safe on any thread.
     */
    public void readBodies(BodyStates into) {
        publisher.read(into);
    }

    // ---- the update ----

    /** One update with this world's parameters. Returns the new state hash. */
    public long update() {
        return update(config);
    }

    /**
     * One update with {@code override} instead of this world's parameters (for this call only).
     * Order is part of the determinism contract; each stage is described in docs/step-pipeline.md.
     * Returns the new state hash.
     */
    public long update(WorldConfig override) {
        beginUpdate(requireConfig(override));
        try {
            wakeAllIfSleepingOff();
            applyQueuedChanges();
            latchUserForces();
            if (somethingMoves()) {
                for (int i = 0; i < active.iterations(); i++) {
                    integrate();
                    followScripts(i);
                    findPairs();
                    collide();
                    solveContacts();
                    solveJoints();
                    dispatchCallbacks();
                    applyChangesFromCallbacks();
                }
            } else {
                restIterations();
            }
            checkFinite();
            finishUpdate();
            publishUpdatedSnapshot();
            return stateHash;
        } finally {
            endUpdate();
        }
    }

    /** Marks the world as updating on this thread, so callback requests go to the per-iteration queue. */
    private void beginUpdate(WorldConfig cfg) {
        requireHealthy("update");
        synchronized (queueLock) {
            if (updatingThread != null) {
                throw new IllegalStateException("world is locked: update called during update " + (updateCount + 1));
            }
            updatingThread = Thread.currentThread();
        }
        active = cfg;
    }

    private void endUpdate() {
        duringUpdate.clear();
        active = null;
        synchronized (queueLock) {
            updatingThread = null;
        }
    }

    /** Start of the update: with sleeping off in the active configuration, nothing stays asleep. */
    private void wakeAllIfSleepingOff() {
        if (!active.sleep().enabled()) {
            dynamics.wakeAll();
        }
    }

    /**
     * Wakes every asleep body (see {@link Body#wake()}), for changes the engine cannot see, such as
     * a new gravity. Call between updates or from a callback.
     */
    public void wakeAll() {
        dynamics.wakeAll();
    }

    /**
     * Apply point 1, start of the update. Reads the queue of requests made outside an update (any
     * thread); writes the body and connector lists, cannot-collide sets, and fires removal
     * callbacks, in request order.
     */
    private void applyQueuedChanges() {
        ArrayList<PendingChange> batch;
        synchronized (queueLock) {
            if (queued.isEmpty()) {
                return;
            }
            batch = queued;
            queued = draining;
            draining = batch;
        }
        for (int i = 0; i < batch.size(); i++) {
            apply(batch.get(i));
        }
        batch.clear();
        applyChangesFromCallbacks();
    }

    /**
     * Start of the update. Reads each moving body's pending programmer forces; writes them as the
     * constant forces of this update.
     */
    private void latchUserForces() {
        dynamics.latchUserForces();
    }

    /**
     * Whether an iteration could change anything: some body is awake and simulated, or connectors
     * or joints exist (their stages keep state of their own). False in an update in which every
     * body is asleep or static, the one {@link #restIterations} stands for.
     */
    private boolean somethingMoves() {
        return dynamics.movingCount() > 0 || !dynamics.connectors().isEmpty() || !dynamics.joints().joints().isEmpty();
    }

    /**
     * The iterations of an update in which nothing moves, without running them: no moving proxy
     * means no pair, so no contact, impulse or callback, and no body to integrate. What the
     * iterations would leave is an empty contact set and an empty warm-start cache, which is what
     * this writes; an all-asleep update therefore costs nothing per body (docs/step-pipeline.md).
     */
    private void restIterations() {
        contacts.rest();
    }

    /**
     * Integration of one iteration: (connector forces → integrator sub-step) × substeps. Reads the
     * active configuration, latched forces, connectors and every moving body's state; writes moving
     * bodies' positions, angles, velocities and connectors' length and tension. Nothing with the
     * soft step, whose contact solve integrates ({@link crappy.dynamics.SoftStep}).
     */
    private void integrate() {
        if (active.contacts().soft()) {
            // the soft step integrates inside its contact solve, after finding the contacts
            return;
        }
        dynamics.integrate(active.integrator(), active.substepDeltaT(), active.substeps(), active.gravity().x(),
                active.gravity().y());
    }

    /**
     * Scripted kinematic bodies take their scripts' poses at the end of iteration {@code i} exactly
     * (docs/joints.md). The last iteration ends at the time {@link #time()} reports after the
     * update, computed the same way, so a script is followed to the bit at every update.
     */
    private void followScripts(int i) {
        double end;
        if (i == active.iterations() - 1) {
            boolean sameDeltaT = Double.doubleToRawLongBits(active.deltaT()) == Double.doubleToRawLongBits(timeDeltaT);
            end = sameDeltaT ? timeBase + (updateCount + 1 - timeBaseCount) * timeDeltaT : time() + active.deltaT();
        } else {
            end = time() + (i + 1) * active.iterationDeltaT();
        }
        dynamics.followScripts(end);
    }

    /**
     * Joint stage, after the contacts (docs/joints.md). Reads joints and their bodies' poses and
     * velocities; writes velocities, poses and the joints' impulses. The passes are the contact
     * settings' counts.
     */
    private void solveJoints() {
        dynamics.joints().solve(active.iterationDeltaT(), active.contacts().velocityPasses(),
                active.contacts().positionPasses());
    }

    /**
     * Broad phase. Reads bodies' shapes, transforms and velocities (for the speculative margin);
     * writes candidate pairs in id order. See docs/collision.md.
     */
    private void findPairs() {
        contacts.findPairs(dynamics, active.iterationDeltaT());
    }

    /** Narrow phase. Reads candidate pairs and collision filters; writes contact manifolds in pair order. */
    private void collide() {
        contacts.collide();
    }

    /**
     * Contact response. Reads manifolds and the warm-start cache; writes velocities (impulses),
     * positions (penetration correction) and the warm-start cache. With the soft step, the
     * iteration's sub-steps too: velocities and poses of every moving body.
     */
    private void solveContacts() {
        if (active.contacts().soft()) {
            contacts.solveSoft(dynamics, active.substepDeltaT(), active.substeps(), active.contacts(),
                    active.gravity().x(), active.gravity().y());
            return;
        }
        contacts.solve(active.iterationDeltaT(), active.contacts(), active.constantAccelerationFraction(),
                active.gravity().length());
    }

    /** Reads this iteration's contacts; calls collidedWith per touching pair, then collidedWithTags per body, in id order. */
    private void dispatchCallbacks() {
        contacts.dispatchCallbacks();
    }

    /**
     * Apply point 2, end of every iteration. Reads requests made by callbacks during this update;
     * writes the body and connector lists and fires removal callbacks, in request order. Requests
     * made by those callbacks are applied in the same pass.
     */
    private void applyChangesFromCallbacks() {
        for (int i = 0; i < duringUpdate.size(); i++) {
            apply(duringUpdate.get(i));
        }
        duringUpdate.clear();
    }

    private void apply(PendingChange change) {
        if (change instanceof PendingChange.AddBody c) {
            dynamics.insert(c.body());
        } else if (change instanceof PendingChange.RemoveBody c) {
            if (c.body().isInWorld()) {
                contacts.wakeSleepersNear(dynamics, c.body());
            }
            if (dynamics.remove(c.body())) {
                c.body().callbacks().removedFromWorld();
            }
        } else if (change instanceof PendingChange.AddConnector c) {
            dynamics.insert(c.connector());
        } else if (change instanceof PendingChange.RemoveConnector c) {
            dynamics.remove(c.connector());
        } else if (change instanceof PendingChange.AddJoint c) {
            dynamics.joints().insert(c.joint());
        } else if (change instanceof PendingChange.RemoveJoint c) {
            dynamics.joints().remove(c.joint());
        }
    }

    /**
     * End of the iterations. Reads every awake moving body's motion state (an asleep body's was
     * checked while it was last awake and has not changed since) and every connector's length and
     * tension; writes nothing, or on the first NaN or infinity (in id order) records the failure and
     * throws {@link NonFiniteStateException}, so the update count, the state hash and the snapshot
     * stay those of the last good update and no recorder ever sees the value.
     */
    private void checkFinite() {
        try {
            FiniteCheck.check(updateCount + 1, dynamics, dynamics.connectors());
        } catch (NonFiniteStateException e) {
            failure = e;
            throw e;
        }
    }

    private void requireHealthy(String what) {
        if (failure != null) {
            throw new IllegalStateException("world failed: " + failure.getMessage() + "; " + what
                    + " refused until a captured state is restored");
        }
    }

    /**
     * End of the update. Reads the active deltaT and the awake bodies' state; clears the latched
     * programmer forces, runs the sleep stage when the active configuration enables sleeping
     * (still times, islands, falling asleep), and writes the update count, the clock and the state
     * hash, which re-hashes only the bodies that were awake before the sleep stage.
     */
    private void finishUpdate() {
        dynamics.clearUserForces();
        updated.collect(dynamics);
        contacts.updateSleep(dynamics, active.sleep(), active.deltaT());
        if (Double.doubleToRawLongBits(active.deltaT()) != Double.doubleToRawLongBits(timeDeltaT)) {
            timeBase = time();
            timeBaseCount = updateCount;
            timeDeltaT = active.deltaT();
        }
        updateCount++;
        stateHash = hasher.hash(updateCount, dynamics, updated, dynamics.joints().joints());
    }

    /** Reads every body and connector; writes the staging copy readers build {@link #snapshot()} from. */
    private void publishSnapshot() {
        publisher.publish(updateCount, time(), stateHash, dynamics.bodies(), dynamics.connectors(),
                dynamics.joints().joints());
    }

    /** As {@link #publishSnapshot()} at the end of an update, copying only the bodies it may have changed. */
    private void publishUpdatedSnapshot() {
        publisher.publish(updateCount, time(), stateHash, dynamics.bodies(), dynamics.connectors(),
                dynamics.joints().joints(), dynamics.bodiesVersion(), updated);
    }

    /**
     * How many bodies the world's per-body storage (the contact stages' and the state hash's) has
     * room for: bounded by the most bodies in the world at once, however many ids have been given out.
     */
    int perBodyCapacity() {
        return Math.max(contacts.perBodyCapacity(), hasher.capacity());
    }

    // ---- full state ----

    /**
     * The full state, for restoring later (keyframes, bisecting a divergence). Call between updates
     * with no queued changes, so the state is exactly that after the last update.
     */
    public WorldState capture() {
        requireNotUpdating("capture");
        requireHealthy("capture");
        synchronized (queueLock) {
            if (!queued.isEmpty()) {
                throw new IllegalStateException("cannot capture: " + queued.size()
                        + " queued changes are not applied yet (they apply at the start of update "
                        + (updateCount + 1) + ")");
            }
        }
        return new WorldState(dynamics.capture(), contacts.capture(), updateCount, timeBase, timeBaseCount, timeDeltaT, stateHash, config);
    }

    /**
     * Puts the world back into {@code state}, which must come from this world: the same body and
     * connector objects, their values, the ids to allocate next, the clock and the configuration.
     * Queued changes are discarded. No callbacks fire.
     */
    public void restore(WorldState state) {
        if (state == null) {
            throw new IllegalArgumentException("world state must not be null");
        }
        requireNotUpdating("restore");
        synchronized (queueLock) {
            queued.clear();
        }
        dynamics.restore(state.dynamics());
        contacts.restore(state.contacts());
        updateCount = state.updateCount();
        timeBase = state.timeBase();
        timeBaseCount = state.timeBaseCount();
        timeDeltaT = state.timeDeltaT();
        stateHash = state.stateHash();
        config = state.config();
        failure = null;
        publishSnapshot();
    }

    private void requireNotUpdating(String what) {
        if (updatingThread != null) {
            throw new IllegalStateException("world is locked: " + what + " called during update " + (updateCount + 1));
        }
    }
}
