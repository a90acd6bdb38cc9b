package crappy.dynamics;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;

/**
 * The bodies and connectors of one world and how they move: the registry (id allocation, id-ordered
 * lists) and the integration stage. The world owns one and drives it; its stage methods are called
 * only from the world's update, on one thread.
 *
 * <p>Deterministic because every list is kept in id order and ids are allocated in creation order,
 * so every loop visits bodies and connectors in the same order on every run.
 */
public final class Dynamics {
    private final ArrayList<Body> bodies = new ArrayList<>();
    private final ArrayList<Connector> connectors = new ArrayList<>();
    private final List<Body> bodiesView = Collections.unmodifiableList(bodies);
    private final List<Connector> connectorsView = Collections.unmodifiableList(connectors);
    /** The joints between these bodies (registry and stage). */
    private final Joints joints = new Joints();
    /** Whether some moving body follows a script ({@link #followScripts}); rebuilt with {@link #moving}. */
    private boolean anyScripted;
    /**
     * Dynamic and kinematic bodies in the world, in id order: the only ones integration and the
     * broad phase's moving proxies touch (every body, static ones too, while stage skipping is off).
     */
    Body[] moving = new Body[16];
    int movingCount;
    /**
     * Asleep bodies in the world, in id order ({@link SleepSettings}): not integrated, but still
     * broad-phase proxies, so that anything coming near them is found and wakes them.
     */
    Body[] sleepers = new Body[0];
    int sleeperCount;
    /**
     * A body joined or left the world, fell asleep or woke since {@link #moving} and
     * {@link #sleepers} were built: they are rebuilt when next needed ({@link #refreshSleepLists}),
     * so adding n bodies at one apply point costs one rebuild, not n.
     */
    private boolean sleepChanged;
    /** Counts rebuilds of {@link #moving} and {@link #sleepers}, so indexes built from them know when to rebuild. */
    long listsVersion;
    /** Skip work a scene does not need; off only to measure what that saves. See {@link #setStageSkipping}. */
    private boolean skipUnused = true;
    /**
     * Every moving body's force accumulator already holds gravity plus its latched force for
     * {@link #forcesGx}, {@link #forcesGy}: true only while there are no connectors, since then
     * nothing in a force evaluation depends on the state being evaluated.
     */
    private boolean forcesValid;
    /**
     * Counts changes to the body list and to any body's collision filter, so per-iteration lookups
     * built from them (the contact stage's id table, static index and filter unions) are rebuilt
     * only when something changed.
     */
    long version;
    /** The integrators' per-sub-step scratch (start state, slope sums), with room for every moving body. */
    private final RungeKuttaScratch scratch = new RungeKuttaScratch();
    private long forcesGx;
    private long forcesGy;
    private final Object idLock = new Object();
    private int nextBodyId;
    private int nextConnectorId;

    /** Creates a body with the next id; it joins the simulation when {@link #insert(Body)} is called. */
    public Body createBody(BodyDef def) {
        Checks.notNull("body definition", def);
        synchronized (idLock) {
            return new Body(this, nextBodyId++, def);
        }
    }

    /**
     * Creates a body with id {@code id}, for rebuilding a captured state in a new registry: the ids
     * from the next one up to {@code id} are skipped (in the captured registry they belonged to
     * bodies that have gone) and never given out. Rejected when {@code id} is already given out.
     */
    public Body createBodyWithId(int id, BodyDef def) {
        Checks.notNull("body definition", def);
        synchronized (idLock) {
            requireFree("body", id, nextBodyId);
            nextBodyId = id + 1;
            return new Body(this, id, def);
        }
    }

    /**
     * Creates a connector with the next id. It joins the simulation, and an implicit natural length
     * is measured, when {@link #insert(Connector)} is called.
     */
    public Connector createConnector(ConnectorDef def) {
        Checks.notNull("connector definition", def);
        requireOwned(def.bodyA());
        requireOwned(def.bodyB());
        synchronized (idLock) {
            return new Connector(nextConnectorId++, def);
        }
    }

    /** As {@link #createConnector}, with id {@code id}, skipping ids as {@link #createBodyWithId} does. */
    public Connector createConnectorWithId(int id, ConnectorDef def) {
        Checks.notNull("connector definition", def);
        requireOwned(def.bodyA());
        requireOwned(def.bodyB());
        synchronized (idLock) {
            requireFree("connector", id, nextConnectorId);
            nextConnectorId = id + 1;
            return new Connector(id, def);
        }
    }

    private static void requireFree(String what, int id, int next) {
        if (id < next) {
            throw new IllegalArgumentException(what + " id " + id + " is already given out: the next free " + what
                    + " id is " + next);
        }
    }

    /** True when {@code body} was created by this registry. */
    public boolean owns(Body body) {
        return body.owner == this;
    }

    private void requireOwned(Body body) {
        if (body.owner != this) {
            throw new IllegalArgumentException(body + " belongs to a different world");
        }
    }

    /** Bodies in the world, in id order (read-only, live). */
    public List<Body> bodies() {
        return bodiesView;
    }

    /** Connectors in the world, in id order (read-only, live). */
    public List<Connector> connectors() {
        return connectorsView;
    }

    /** The joints of this world: registry and stage. */
    public Joints joints() {
        return joints;
    }

    /** Puts a created body into the simulation, keeping id order. No-op when it is already in. */
    public void insert(Body body) {
        requireOwned(body);
        if (body.inWorld) {
            return;
        }
        body.inWorld = true;
        int at = insertionIndex(bodies, body.id());
        bodies.add(at, body);
        reindexFrom(at);
        rebuildMoving();
    }

    /**
     * Takes a body out of the simulation together with every connector and joint attached to it. Returns false
     * when it was not in. Fires no callback: the world does that.
     */
    public boolean remove(Body body) {
        if (!body.inWorld || body.owner != this) {
            return false;
        }
        while (!body.connectors.isEmpty()) {
            remove(body.connectors.get(body.connectors.size() - 1));
        }
        joints.removeAttachedTo(body);
        body.inWorld = false;
        int at = body.index;
        bodies.remove(at);
        body.index = -1;
        reindexFrom(at);
        rebuildMoving();
        return true;
    }

    /** Brings {@link Body#index} of the bodies from list position {@code from} on up to date. */
    private void reindexFrom(int from) {
        for (int i = from, n = bodies.size(); i < n; i++) {
            bodies.get(i).index = i;
        }
    }

    /**
     * Puts a created connector into the simulation and updates both bodies' cannot-collide sets.
     * Returns false (and does nothing) when either body is no longer in the world.
     */
    public boolean insert(Connector connector) {
        if (connector.inWorld) {
            return true;
        }
        if (!connector.bodyA().inWorld || !connector.bodyB().inWorld) {
            return false;
        }
        connector.inWorld = true;
        connector.bodyA().wake();
        connector.bodyB().wake();
        connector.joinWorld();
        connectors.add(insertionIndex(connectors, connector.id()), connector);
        attach(connector.bodyA(), connector);
        attach(connector.bodyB(), connector);
        return true;
    }

    /** Takes a connector out and updates both bodies' cannot-collide sets. Returns false when it was not in. */
    public boolean remove(Connector connector) {
        if (!connector.inWorld) {
            return false;
        }
        connector.inWorld = false;
        connector.bodyA().wake();
        connector.bodyB().wake();
        forcesValid = false;
        connectors.remove(connector);
        connector.bodyA().connectors.remove(connector);
        connector.bodyA().connectorsChanged();
        connector.bodyB().connectors.remove(connector);
        connector.bodyB().connectorsChanged();
        return true;
    }

    private static void attach(Body body, Connector connector) {
        body.connectors.add(insertionIndex(body.connectors, connector.id()), connector);
        body.connectorsChanged();
    }

    private static int insertionIndex(List<?> sorted, int id) {
        int lo = 0;
        int hi = sorted.size();
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (idOf(sorted.get(mid)) < id) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    private static int idOf(Object o) {
        return o instanceof Body b ? b.id() : ((Connector) o).id();
    }

    /**
     * Stage skipping (on by default): no force re-evaluation at trial states while there are no
     * connectors (forces are then constant through an update), no integration of static bodies,
     * and no broad-phase proxies for bodies that can collide with nothing. Off, every stage visits
     * every body at every evaluation, as a pipeline that models nothing about its scene would.
     * Results are bit-identical either way; the switch exists to measure the saving (the
     * accuracy study's stage table).
     */
    public void setStageSkipping(boolean enabled) {
        skipUnused = enabled;
        rebuildMoving();
    }

    /** True unless stage skipping was turned off. */
    public boolean skipsUnusedStages() {
        return skipUnused;
    }

    private boolean integrates(Body b) {
        return (!skipUnused || b.type() != BodyType.STATIC) && !b.asleep;
    }

    /** The body list changed: per-iteration lookups rebuild, and the moving lists before their next use. */
    private void rebuildMoving() {
        version++;
        forcesValid = false;
        sleepChanged = true;
    }

    /**
     * Rebuilds {@link #moving} and {@link #sleepers} from the body list. Both arrays keep room for
     * every body in the world, so bodies falling asleep and waking never allocate (only a longer
     * body list does); the loops index the list, since this runs too rarely for the compiler to
     * remove an iterator.
     */
    private void rebuildLists() {
        forcesValid = false;
        sleepChanged = false;
        listsVersion++;
        int total = bodies.size();
        int n = 0;
        int asleep = 0;
        for (int j = 0; j < total; j++) {
            Body b = bodies.get(j);
            if (integrates(b)) {
                n++;
            } else if (b.asleep) {
                asleep++;
            }
        }
        if (sleepers.length < total) {
            sleepers = new Body[Math.max(total, 2 * sleepers.length)];
        }
        int k = 0;
        for (int j = 0; j < total; j++) {
            Body b = bodies.get(j);
            if (b.asleep) {
                sleepers[k++] = b;
            }
        }
        // drop references to bodies no longer asleep (or no longer in the world)
        Arrays.fill(sleepers, asleep, Math.max(asleep, sleeperCount), null);
        sleeperCount = asleep;
        if (moving.length < total) {
            moving = new Body[Math.max(total, 2 * moving.length)];
        }
        int i = 0;
        anyScripted = false;
        for (int j = 0; j < total; j++) {
            Body b = bodies.get(j);
            if (integrates(b)) {
                moving[i++] = b;
                anyScripted |= b.script != null;
            }
        }
        for (int j = i; j < movingCount; j++) {
            moving[j] = null;
        }
        movingCount = n;
    }

    // ---- sleeping ----

    /** {@code body} has just woken: the lists change, and every body joined to it by a connector wakes too. */
    void woke(Body body) {
        sleepChanged = true;
        forcesValid = false;
        for (int i = 0, n = body.connectors.size(); i < n; i++) {
            Connector c = body.connectors.get(i);
            c.bodyA().wake();
            c.bodyB().wake();
        }
        for (int i = 0, n = body.joints.size(); i < n; i++) {
            body.joints.get(i).other(body).wake();
        }
    }

    /** A body has just fallen asleep. */
    void sleepersChanged() {
        sleepChanged = true;
        forcesValid = false;
    }

    /** Brings {@link #moving} and {@link #sleepers} up to date after bodies joined, left, fell asleep or woke. */
    void refreshSleepLists() {
        if (sleepChanged) {
            rebuildLists();
        }
    }

    /**
     * How many bodies are awake and simulated (dynamic and kinematic ones, every body while stage
     * skipping is off), bringing the lists up to date first. These, with {@link #moving(int)}, are
     * the only bodies an update can change: an asleep body's state stays as it was until something
     * wakes it, which puts it back in this list, and a static body never moves.
     */
    public int movingCount() {
        refreshSleepLists();
        return movingCount;
    }

    /** The awake simulated body at {@code index} of {@link #movingCount()}, in id order. */
    public Body moving(int index) {
        return moving[index];
    }

    /**
     * Counts changes to the body list, to a body's collision filter and restores: state kept per
     * body outside this registry (the state hash's terms, snapshot staging) must be rebuilt when it
     * changed, since bodies may have come, gone or been put back.
     */
    public long bodiesVersion() {
        return version;
    }

    /** True while some body in the world is asleep. */
    public boolean anyAsleep() {
        refreshSleepLists();
        return sleeperCount > 0;
    }

    /** Wakes every asleep body (see {@link Body#wake()}); still times of awake bodies are kept. */
    public void wakeAll() {
        refreshSleepLists();
        for (int i = 0, n = sleeperCount; i < n; i++) {
            sleepers[i].wake();
        }
        refreshSleepLists();
    }

    // ---- stages ----

    /**
     * Start of an update. Reads each moving body's pending programmer forces; writes its latched
     * forces (constant for this update) and clears the pending ones.
     */
    public void latchUserForces() {
        refreshSleepLists();
        forcesValid = false;
        for (int i = 0; i < movingCount; i++) {
            moving[i].latchUserForces();
        }
    }

    /**
     * Integration of one iteration: {@code substeps} sub-steps of {@code h} with {@code integrator};
     * for improved Euler and RK4 without connectors, the one closed-form step those sub-steps
     * compute exactly ({@link Integrator#exactForConstantAcceleration}). Reads gravity, latched forces, connector definitions and every moving body's state; writes
     * moving bodies' positions, angles and velocities and connectors' length and tension. Costs
     * nothing when no body moves.
     */
    public void integrate(Integrator integrator, double h, int substeps, double gx, double gy) {
        refreshSleepLists();
        if (movingCount == 0) {
            return;
        }
        if (integrator.exactForConstantAcceleration() && connectors.isEmpty()) {
            // Without connectors the forces cannot depend on the state, so the iteration's sub-steps
            // are exact constant-acceleration motion: one closed-form step does them all.
            evaluateForces(gx, gy);
            double iteration = h * substeps;
            for (int i = 0; i < movingCount; i++) {
                moving[i].constantAccelerationStep(iteration);
            }
            return;
        }
        scratch.ensure(movingCount);
        for (int s = 0; s < substeps; s++) {
            integrator.advance(this, scratch, h, gx, gy);
        }
    }

    /**
     * The velocity half of a soft-step sub-step ({@link SoftStep}): forces at the current state
     * (gravity, latched forces, connectors), then every moving body's velocity advanced by
     * {@code h}. Reads and writes as {@link #integrate}, velocities only.
     */
    void integrateVelocities(double h, double gx, double gy) {
        refreshSleepLists();
        evaluateForces(gx, gy);
        for (int i = 0; i < movingCount; i++) {
            moving[i].integrateVelocity(h);
        }
    }

    /**
     * The position half of a soft-step sub-step: every moving body advanced by {@code h} at its
     * velocity, except scripted kinematic bodies, which {@link #followScripts} has already put at
     * the iteration's end. cos and sin are kept current only when connectors read them; the rest
     * wait for {@link #refreshTrig}.
     */
    void integratePositions(double h) {
        boolean trig = forcesReadOrientation();
        for (int i = 0; i < movingCount; i++) {
            Body b = moving[i];
            if (b.script == null) {
                b.integratePosition(h, trig);
            }
        }
    }

    /** After a soft step's sub-steps: every moving body's cos and sin computed for its final angle. */
    void refreshTrig() {
        for (int i = 0; i < movingCount; i++) {
            moving[i].refreshTrig();
        }
    }

    /**
     * After the integration of an iteration ending at simulated time {@code t}: every scripted
     * kinematic body is put exactly where its script says for {@code t}, with the script's velocity
     * from then on (see {@link KinematicScript}). Reads the scripts; writes those bodies' poses and
     * velocities. Costs nothing when no body follows a script.
     */
    public void followScripts(double t) {
        refreshSleepLists();
        if (!anyScripted) {
            return;
        }
        for (int i = 0; i < movingCount; i++) {
            if (moving[i].script != null) {
                moving[i].followScript(t);
            }
        }
    }

    /** End of an update. Clears every moving body's latched forces. */
    public void clearUserForces() {
        refreshSleepLists();
        forcesValid = false;
        for (int i = 0; i < movingCount; i++) {
            moving[i].clearUserForces();
        }
    }

    /**
     * Whether a force evaluation reads the bodies' orientation: only connectors do (gravity and
     * the latched programmer forces are fixed for the update), so without them an integrator's
     * intermediate stages need no cos and sin.
     */
    boolean forcesReadOrientation() {
        return !connectors.isEmpty();
    }

    /**
     * One force evaluation at the current (trial) state: gravity, latched forces, connector tension.
     * Without connectors the result cannot depend on the state, so while skipping it is computed
     * once per update (and again when the moving bodies or gravity change) and then reused: the
     * same values, bit for bit, without the pass.
     */
    void evaluateForces(double gx, double gy) {
        if (skipUnused && connectors.isEmpty()) {
            long bx = Double.doubleToRawLongBits(gx);
            long by = Double.doubleToRawLongBits(gy);
            if (forcesValid && bx == forcesGx && by == forcesGy) {
                return;
            }
            forcesValid = true;
            forcesGx = bx;
            forcesGy = by;
        }
        for (int i = 0; i < movingCount; i++) {
            moving[i].resetForces(gx, gy);
        }
        for (int i = 0, n = connectors.size(); i < n; i++) {
            connectors.get(i).applyForces();
        }
    }

    // ---- full state ----

    /** Everything needed to put this registry back exactly as it is now. */
    public DynamicsState capture() {
        List<BodyState> bodyStates = new ArrayList<>(bodies.size());
        for (Body b : bodies) {
            bodyStates.add(BodyState.of(b));
        }
        List<ConnectorState> connectorStates = new ArrayList<>(connectors.size());
        for (Connector c : connectors) {
            connectorStates.add(new ConnectorState(c, c.length, c.tension));
        }
        synchronized (idLock) {
            return new DynamicsState(bodyStates, connectorStates, nextBodyId, nextConnectorId, joints.capture());
        }
    }

    /**
     * Puts back a captured state: exactly the captured bodies and connectors, with their captured
     * values, are in the world afterwards (the same objects, so references held by the game stay
     * valid); anything added since is taken out without callbacks.
     */
    public void restore(DynamicsState state) {
        for (BodyState s : state.bodies()) {
            requireOwned(s.body());
        }
        for (Connector c : new ArrayList<>(connectors)) {
            remove(c);
        }
        for (Body b : new ArrayList<>(bodies)) {
            remove(b);
        }
        for (BodyState s : state.bodies()) {
            s.applyTo(s.body());
            insert(s.body());
        }
        for (ConnectorState s : state.connectors()) {
            Connector c = s.connector();
            insert(c);
            c.length = s.length();
            c.tension = s.tension();
        }
        joints.restore(state.joints());
        // last: inserting a connector or joint wakes its bodies, but a restore puts back the captured sleep state
        for (BodyState s : state.bodies()) {
            s.body().asleep = s.asleep();
            s.body().stillTime = s.stillTime();
        }
        version++;
        rebuildLists();
        synchronized (idLock) {
            nextBodyId = state.nextBodyId();
            nextConnectorId = state.nextConnectorId();
        }
    }
}
