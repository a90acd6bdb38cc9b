package crappy.dynamics;

import crappy.geometry.MassProperties;
import crappy.geometry.Shape;
import crappy.math.DMath;
import crappy.math.Rot;
import crappy.math.Transform;
import crappy.math.Vec2;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Locale;

/**
 * A rigid body: one shape, its mass properties, its motion state and its collision filter.
 *
 * <p>State is kept in primitive fields so the update loop allocates nothing. The body rotates
 * about its centre of mass, which is the physically right pivot; its reported {@link #position()}
 * is its origin, the point its shape is defined relative to. Angles are stored with their cosine
 * and sine, recomputed (through {@link DMath}) only when the angle's bits change.
 *
 * <p>Force semantics follow the body type (see {@link BodyType}): a static body refuses every force,
 * impulse and velocity; a kinematic body ignores engine forces (gravity, connectors, contacts) but
 * takes what the programmer applies; a dynamic body takes both. A frozen position holds the linear
 * velocity at zero and ignores linear forces; a frozen rotation does the same for the angular part.
 *
 * <p>Forces and torques the programmer applies accumulate until the next update begins, then act
 * at a constant rate for that whole update and are cleared at its end. Impulses change the
 * velocity at once. Call the mutating methods from the thread that runs the update (between
 * updates, or from a callback during one); readers on other threads use the world's snapshot.
 *
 * <p>Sleeping (only when the world's {@link SleepSettings} enable it): an asleep body is not
 * simulated and has zero velocity. Every mutator that changes its motion, forces, freezing or
 * collision filter wakes it, as does {@link #wake()}.
 */
public final class Body {
    private final int id;
    private final BodyDef def;
    /** The definition's type, kept here: every stage asks it, per body and per pair. */
    private final BodyType type;
    private final Shape shape;
    private final double mass;
    private final double inverseMass;
    private final double inertia;
    private final double inverseInertia;
    /** Centre of mass in body-local coordinates. */
    final double localCx;
    final double localCy;
    /** Penetration this body's contacts leave uncorrected (see {@link ContactSolver#slopFor}). */
    final double slop;
    /** The {@link Dynamics} that created this body; a body belongs to exactly one world. */
    final Dynamics owner;
    private final BodyView view = new View();
    /** The scripted motion of a kinematic body ({@link ScriptedMotion}), or null. */
    final KinematicScript script;

    private boolean positionFrozen;
    private boolean rotationFrozen;
    private boolean intangible;
    private int tags;
    private int canCollideWith;
    private double restitution;
    private double friction;
    private Object userData;
    private BodyCallbacks callbacks;

    // Motion state, world space.
    double cx;
    double cy;
    double angle;
    double cos;
    double sin;
    /**
     * True while cos and sin lag the angle: set by a Runge-Kutta stage that nothing will read the
     * orientation of ({@link #setAngleLeavingTrig}), cleared by the next {@link #setAngle}, which
     * every integrator step ends with.
     */
    private boolean trigStale;
    /** Velocity of the centre of mass. */
    double vx;
    double vy;
    /** Angular velocity, rad/s, anticlockwise positive. */
    double w;

    // Forces the programmer applied since the last update began, then latched for the current one.
    double pendingForceX;
    double pendingForceY;
    double pendingTorque;
    double userForceX;
    double userForceY;
    double userTorque;

    // Force accumulator of one evaluation.
    double forceX;
    double forceY;
    double torque;

    /** Connectors attached to this body, in connector id order. */
    final ArrayList<Connector> connectors = new ArrayList<>(2);
    /** Joints attached to this body, in joint id order. */
    final ArrayList<Joint> joints = new ArrayList<>(0);
    /** Not simulated until woken ({@link SleepSettings}); velocities are 0 while set. */
    boolean asleep;
    /** Simulated seconds this body has been still at the ends of updates ({@link SleepSettings}); 0 while sleeping is off. */
    double stillTime;
    private static final int[] NO_IDS = new int[0];
    /**
     * Sorted ids of bodies this body must not collide with (from collisions-disabled connectors);
     * {@link #NO_IDS} itself when there are none, so the narrow phase's filter can tell without
     * reading another object.
     */
    private int[] cannotCollide = NO_IDS;
    boolean inWorld;
    /** Position in the world's id-ordered body list while in it, −1 otherwise ({@link #index()}). */
    int index = -1;

    Body(Dynamics owner, int id, BodyDef def) {
        this.owner = owner;
        this.id = id;
        this.def = def;
        this.type = def.type();
        this.shape = def.shape();
        MassProperties mp = shape.massProperties(def.density());
        this.localCx = mp.centroid().x();
        this.localCy = mp.centroid().y();
        this.slop = ContactSolver.slopFor(shape);
        this.mass = def.bodyMass();
        this.inertia = def.bodyInertia();
        this.script = def.script();
        // A static body's shape may be massless (edges, lines); it never divides by its mass.
        boolean moves = def.type() != BodyType.STATIC;
        this.inverseMass = moves ? 1.0 / mass : 0.0;
        this.inverseInertia = moves ? 1.0 / inertia : 0.0;
        this.positionFrozen = def.positionFrozen();
        this.rotationFrozen = def.rotationFrozen();
        this.intangible = def.intangible();
        this.tags = def.tags();
        this.canCollideWith = def.canCollideWith();
        this.restitution = def.restitution();
        this.friction = def.friction();
        this.userData = def.userData();
        this.callbacks = def.callbacks();
        placeOrigin(def.position().x(), def.position().y(), def.angle());
        this.vx = positionFrozen ? 0.0 : def.velocity().x();
        this.vy = positionFrozen ? 0.0 : def.velocity().y();
        this.w = rotationFrozen ? 0.0 : def.angularVelocity();
        if (script != null) {
            followScript(0.0);
        }
    }

    /**
     * A scripted kinematic body takes its script's pose at simulated time {@code t} exactly, and the
     * velocity of the script's segment from {@code t} on (of the origin, converted to the centre of
     * mass: v_c = v_o + ω × (c − o)).
     */
    void followScript(double t) {
        KinematicScript s = script;
        int k = s.segmentAt(t);
        placeOrigin(s.x(k, t), s.y(k, t), s.angle(k, t));
        double turn = s.angularVelocity(k);
        vx = s.velocityX(k) - turn * (cy - originY());
        vy = s.velocityY(k) + turn * (cx - originX());
        w = turn;
    }

    // ---- contact-solver interface (package-private, stable) ----

    /** World x of the centre of mass. */
    double centerX() {
        return cx;
    }

    /** World y of the centre of mass. */
    double centerY() {
        return cy;
    }

    /** 1/m for contact response: 0 for static, kinematic and position-frozen bodies. */
    double solverInverseMass() {
        return type() == BodyType.DYNAMIC && !positionFrozen ? inverseMass : 0.0;
    }

    /** 1/I for contact response: 0 for static, kinematic and rotation-frozen bodies. */
    double solverInverseInertia() {
        return type() == BodyType.DYNAMIC && !rotationFrozen ? inverseInertia : 0.0;
    }

    /** Position correction: moves the centre of mass by (dx, dy) and turns about it by dAngle. */
    void moveBy(double dx, double dy, double dAngle) {
        cx += dx;
        cy += dy;
        setAngle(angle + dAngle);
    }

    // ---- internal state helpers ----

    /** Sets the angle, recomputing cos and sin only when its bits change (trig is the costly part). */
    void setAngle(double newAngle) {
        if (trigStale || Double.doubleToRawLongBits(newAngle) != Double.doubleToRawLongBits(angle)) {
            angle = newAngle;
            cos = DMath.cos(newAngle);
            sin = DMath.sin(newAngle);
            trigStale = false;
        }
    }

    /** Puts the origin at (x, y) with orientation {@code a}: c = origin + R(a)·localCentroid. */
    private void placeOrigin(double x, double y, double a) {
        angle = a;
        cos = DMath.cos(a);
        sin = DMath.sin(a);
        cx = x + cos * localCx - sin * localCy;
        cy = y + sin * localCx + cos * localCy;
    }

    /** Puts back captured motion values exactly; cos and sin are recomputed from the angle. */
    void restoreMotion(double newCx, double newCy, double newAngle, double newVx, double newVy, double newW) {
        cx = newCx;
        cy = newCy;
        angle = newAngle;
        cos = DMath.cos(newAngle);
        sin = DMath.sin(newAngle);
        vx = newVx;
        vy = newVy;
        w = newW;
    }

    /** World x of the origin: c - R·localCentroid. */
    double originX() {
        return cx - (cos * localCx - sin * localCy);
    }

    /** World y of the origin. */
    double originY() {
        return cy - (sin * localCx + cos * localCy);
    }

    /** Linear acceleration from the current force accumulator; zero when it cannot move linearly. */
    double accelerationX() {
        return positionFrozen ? 0.0 : forceX * inverseMass;
    }

    double accelerationY() {
        return positionFrozen ? 0.0 : forceY * inverseMass;
    }

    double angularAcceleration() {
        return rotationFrozen ? 0.0 : torque * inverseInertia;
    }

    /**
     * Sets the angle but leaves cos and sin as they are, until the next {@link #setAngle}: for a
     * Runge-Kutta stage whose orientation nothing reads ({@link RungeKuttaScratch#stepFromStart}).
     */
    void setAngleLeavingTrig(double newAngle) {
        angle = newAngle;
        trigStale = true;
    }

    /** Semi-implicit Euler: velocity from the force at the current state, then position from the new velocity. */
    void symplecticEulerStep(double h) {
        if (!positionFrozen) {
            vx += h * forceX * inverseMass;
            vy += h * forceY * inverseMass;
            cx += h * vx;
            cy += h * vy;
        }
        if (!rotationFrozen) {
            w += h * torque * inverseInertia;
            setAngle(angle + h * w);
        }
    }

    /**
     * The velocity half of {@link #symplecticEulerStep}, for the soft step's sub-steps: the
     * contact solve runs between the two halves.
     */
    void integrateVelocity(double h) {
        if (!positionFrozen) {
            vx += h * forceX * inverseMass;
            vy += h * forceY * inverseMass;
        }
        if (!rotationFrozen) {
            w += h * torque * inverseInertia;
        }
    }

    /**
     * The position half of {@link #symplecticEulerStep}. With {@code trig} false cos and sin are
     * left stale until {@link #refreshTrig}: nothing reads them between the soft step's sub-steps
     * unless connectors do.
     */
    void integratePosition(double h, boolean trig) {
        if (!positionFrozen) {
            cx += h * vx;
            cy += h * vy;
        }
        if (!rotationFrozen) {
            if (trig) {
                setAngle(angle + h * w);
            } else {
                setAngleLeavingTrig(angle + h * w);
            }
        }
    }

    /** Brings cos and sin up to date with the angle, when a step left them stale. */
    void refreshTrig() {
        if (trigStale) {
            setAngle(angle);
        }
    }

    /**
     * Exact motion under the current, constant acceleration over {@code h}: x += h·v + ½h²·a,
     * v += h·a, and likewise for the angle. What improved Euler and RK4 compute when the forces
     * cannot change during the step, in one pass instead of their two or four stages; velocity
     * moves the position even where the acceleration is held at zero, as in their stages.
     */
    void constantAccelerationStep(double h) {
        double ax = accelerationX();
        double ay = accelerationY();
        double alpha = angularAcceleration();
        double half = 0.5 * h * h;
        cx += h * vx + half * ax;
        cy += h * vy + half * ay;
        setAngle(angle + h * w + half * alpha);
        vx += h * ax;
        vy += h * ay;
        w += h * alpha;
    }

    /** Starts a force evaluation: programmer force plus, for dynamic bodies, gravity m·g. */
    void resetForces(double gx, double gy) {
        if (takesEngineForces()) {
            forceX = userForceX + mass * gx;
            forceY = userForceY + mass * gy;
        } else {
            forceX = userForceX;
            forceY = userForceY;
        }
        torque = userTorque;
    }

    /** Start of an update: forces applied since the last one act for the whole of this one. */
    void latchUserForces() {
        userForceX = pendingForceX;
        userForceY = pendingForceY;
        userTorque = pendingTorque;
        pendingForceX = 0.0;
        pendingForceY = 0.0;
        pendingTorque = 0.0;
    }

    /** End of an update: the latched forces are spent. */
    void clearUserForces() {
        userForceX = 0.0;
        userForceY = 0.0;
        userTorque = 0.0;
    }

    /** Whether gravity, connectors and contacts act on this body. */
    boolean takesEngineForces() {
        return type() == BodyType.DYNAMIC;
    }

    /** Adds an engine force (connector tension) at a point offset (rx, ry) from the centre of mass. */
    void addEngineForce(double fx, double fy, double rx, double ry) {
        if (takesEngineForces()) {
            forceX += fx;
            forceY += fy;
            torque += rx * fy - ry * fx;
        }
    }

    /** Rebuilds the cannot-collide set from the attached connectors and joints: cleared and refilled, never patched. */
    void connectorsChanged() {
        int[] ids = new int[connectors.size() + joints.size()];
        int n = 0;
        for (Connector c : connectors) {
            if (!c.collisionsEnabled()) {
                ids[n++] = c.other(this).id();
            }
        }
        for (Joint j : joints) {
            if (!j.collisionsEnabled()) {
                ids[n++] = j.other(this).id();
            }
        }
        Arrays.sort(ids, 0, n);
        int unique = 0;
        for (int i = 0; i < n; i++) {
            if (unique == 0 || ids[unique - 1] != ids[i]) {
                ids[unique++] = ids[i];
            }
        }
        cannotCollide = unique == 0 ? NO_IDS : Arrays.copyOf(ids, unique);
        owner.version++;
    }

    /** True when some connector or joint with collisions disabled joins this body to another. */
    boolean excludesSomePartner() {
        return cannotCollide != NO_IDS;
    }

    public BodyDef def() {
        return def;
    }

    // ---- identity and configuration ----

    /** Stable id, allocated in creation order by the world. */
    public int id() {
        return id;
    }

    /**
     * The body's position in its world's id-ordered body list (0 to the body count − 1), −1 while
     * it is not in the world. Unlike the id it changes, when a body of lower id leaves (only then:
     * such a change also changes {@link Dynamics#bodiesVersion()}); state kept per body outside the
     * registry is indexed by it, so that it is bounded by the bodies in the world rather than by
     * every id ever given out. Index order is id order, so loops over indexes keep the id order.
     */
    public int index() {
        return index;
    }

    public BodyType type() {
        return type;
    }

    public Shape shape() {
        return shape;
    }

    public double mass() {
        return mass;
    }

    /** Moment of inertia about the centre of mass. */
    public double inertia() {
        return inertia;
    }

    public int tags() {
        return tags;
    }

    public void setTags(int newTags) {
        if (newTags != tags) {
            wake();
        }
        tags = newTags;
        owner.version++;
    }

    /** Tag mask of what this body may collide with; negative means anything. */
    public int canCollideWith() {
        return canCollideWith;
    }

    public void setCanCollideWith(int mask) {
        if (mask != canCollideWith) {
            wake();
        }
        canCollideWith = mask;
        owner.version++;
    }

    /** True when contacts with this body are detected and reported but apply no force. */
    public boolean isIntangible() {
        return intangible;
    }

    public void setIntangible(boolean value) {
        if (value != intangible) {
            wake();
        }
        intangible = value;
        owner.version++;
    }

    /** True when a connector with collisions disabled joins this body to {@code other}. */
    public boolean cannotCollideWith(Body other) {
        // most bodies have no such connector: skip the search, which the narrow phase asks per pair
        return cannotCollide != NO_IDS && Arrays.binarySearch(cannotCollide, other.id) >= 0;
    }

    public double restitution() {
        return restitution;
    }

    public double friction() {
        return friction;
    }

    public Object userData() {
        return userData;
    }

    public void setUserData(Object data) {
        userData = data;
    }

    public BodyCallbacks callbacks() {
        return callbacks;
    }

    public void setCallbacks(BodyCallbacks newCallbacks) {
        callbacks = Checks.notNull("body callbacks", newCallbacks);
        owner.version++;
    }

    /** True between the update that added this body and the one that removed it. */
    public boolean isInWorld() {
        return inWorld;
    }

    /** A read-only view of this body (the same object every time). */
    public BodyView view() {
        return view;
    }

    // ---- freezing ----

    public boolean isPositionFrozen() {
        return positionFrozen;
    }

    /** Freezing stops the body where it is: linear velocity becomes zero and stays zero while frozen. */
    public void setPositionFrozen(boolean frozen) {
        if (frozen != positionFrozen) {
            wake();
        }
        positionFrozen = frozen;
        if (frozen) {
            vx = 0.0;
            vy = 0.0;
        }
        owner.version++;
    }

    public boolean isRotationFrozen() {
        return rotationFrozen;
    }

    /** Freezing stops the rotation: angular velocity becomes zero and stays zero while frozen. */
    public void setRotationFrozen(boolean frozen) {
        if (frozen != rotationFrozen) {
            wake();
        }
        rotationFrozen = frozen;
        if (frozen) {
            w = 0.0;
        }
        owner.version++;
    }

    // ---- sleeping ----

    /** True while this body is asleep: not simulated, velocities 0 (see {@link SleepSettings}). */
    public boolean isAsleep() {
        return asleep;
    }

    /** Simulated seconds this body has been still at the ends of updates; 0 while sleeping is off. */
    public double stillTime() {
        return stillTime;
    }

    /**
     * Wakes this body, and through its connectors every body joined to it, and restarts its still
     * time, so it stays awake for at least the world's timeToSleep. Harmless on an awake body.
     */
    public void wake() {
        stillTime = 0.0;
        if (asleep) {
            asleep = false;
            owner.woke(this);
        }
    }

    /** Puts this body to sleep (the sleep stage, for a whole still island): velocities become 0. */
    void fallAsleep() {
        asleep = true;
        vx = 0.0;
        vy = 0.0;
        w = 0.0;
        owner.sleepersChanged();
    }

    // ---- motion state ----

    public Transform transform() {
        return new Transform(position(), new Rot(cos, sin));
    }

    /** World position of the body origin. */
    public Vec2 position() {
        return new Vec2(originX(), originY());
    }

    /** Orientation in radians, anticlockwise; not wrapped, so it counts whole turns. */
    public double angle() {
        return angle;
    }

    public Vec2 centerOfMass() {
        return new Vec2(cx, cy);
    }

    /** Velocity of the centre of mass. */
    public Vec2 velocity() {
        return new Vec2(vx, vy);
    }

    public double angularVelocity() {
        return w;
    }

    // Primitive reads for hot loops (snapshots, hashes, traces) that must not allocate.

    /** World x of the body origin. */
    public double positionX() {
        return originX();
    }

    /** World y of the body origin. */
    public double positionY() {
        return originY();
    }

    /** Cosine of the angle (exactly DMath.cos(angle())). */
    public double angleCos() {
        return cos;
    }

    /** Sine of the angle (exactly DMath.sin(angle())). */
    public double angleSin() {
        return sin;
    }

    public double centerOfMassX() {
        return cx;
    }

    public double centerOfMassY() {
        return cy;
    }

    public double velocityX() {
        return vx;
    }

    public double velocityY() {
        return vy;
    }

    /** Teleports the origin to (x, y) at {@code newAngle}; static bodies never move. */
    public void setTransform(double x, double y, double newAngle) {
        Checks.finite("body x", x);
        Checks.finite("body y", y);
        Checks.finite("body angle", newAngle);
        requireMovable("moved");
        wake();
        placeOrigin(x, y, newAngle);
    }

    /** Sets the velocity of the centre of mass; ignored while the position is frozen. */
    public void setVelocity(double newVx, double newVy) {
        Checks.finite("body vx", newVx);
        Checks.finite("body vy", newVy);
        requireMovable("given a velocity");
        wake();
        if (!positionFrozen) {
            vx = newVx;
            vy = newVy;
        }
    }

    /** Sets the angular velocity; ignored while the rotation is frozen. */
    public void setAngularVelocity(double newW) {
        Checks.finite("body angularVelocity", newW);
        requireMovable("given an angular velocity");
        wake();
        if (!rotationFrozen) {
            w = newW;
        }
    }

    private void requireMovable(String what) {
        if (type() == BodyType.STATIC) {
            throw new IllegalStateException("static body " + id + " cannot be " + what);
        }
    }

    // ---- programmer forces and impulses (world-space vectors) ----

    /** Applies force (fx, fy) at the centre of mass for the whole next update. */
    public void applyForce(double fx, double fy) {
        checkFinite("force", fx, fy);
        addUserForce(fx, fy, 0.0, 0.0);
    }

    /** Applies force (fx, fy) at world point (px, py) for the whole next update: also a torque r × F. */
    public void applyForceAtWorldPoint(double fx, double fy, double px, double py) {
        checkFinite("force", fx, fy);
        checkFinite("world point", px, py);
        addUserForce(fx, fy, px - cx, py - cy);
    }

    /** Applies force (fx, fy) at body-local point (lx, ly) for the whole next update. */
    public void applyForceAtLocalPoint(double fx, double fy, double lx, double ly) {
        checkFinite("force", fx, fy);
        checkFinite("local point", lx, ly);
        addUserForce(fx, fy, leverX(lx, ly), leverY(lx, ly));
    }

    /** Applies torque {@code t} (anticlockwise positive) for the whole next update. */
    public void applyTorque(double t) {
        Checks.finite("torque", t);
        if (type() != BodyType.STATIC) {
            wake();
            pendingTorque += t;
        }
    }

    /** Changes the velocity at once by impulse (jx, jy) through the centre of mass. */
    public void applyImpulse(double jx, double jy) {
        checkFinite("impulse", jx, jy);
        addImpulse(jx, jy, 0.0, 0.0);
    }

    /** Changes linear and angular velocity at once by impulse (jx, jy) at world point (px, py). */
    public void applyImpulseAtWorldPoint(double jx, double jy, double px, double py) {
        checkFinite("impulse", jx, jy);
        checkFinite("world point", px, py);
        addImpulse(jx, jy, px - cx, py - cy);
    }

    /** Changes linear and angular velocity at once by impulse (jx, jy) at body-local point (lx, ly). */
    public void applyImpulseAtLocalPoint(double jx, double jy, double lx, double ly) {
        checkFinite("impulse", jx, jy);
        checkFinite("local point", lx, ly);
        addImpulse(jx, jy, leverX(lx, ly), leverY(lx, ly));
    }

    /** Changes the angular velocity at once by angular impulse {@code j}. */
    public void applyAngularImpulse(double j) {
        Checks.finite("angular impulse", j);
        if (type() != BodyType.STATIC && !rotationFrozen) {
            wake();
            w += j * inverseInertia;
        }
    }

    /** x of R·(local - localCentroid): the lever arm from the centre of mass to a local point. */
    private double leverX(double lx, double ly) {
        return cos * (lx - localCx) - sin * (ly - localCy);
    }

    private double leverY(double lx, double ly) {
        return sin * (lx - localCx) + cos * (ly - localCy);
    }

    private void addUserForce(double fx, double fy, double rx, double ry) {
        if (type() == BodyType.STATIC) {
            return;
        }
        wake();
        pendingForceX += fx;
        pendingForceY += fy;
        pendingTorque += rx * fy - ry * fx;
    }

    private void addImpulse(double jx, double jy, double rx, double ry) {
        if (type() == BodyType.STATIC) {
            return;
        }
        wake();
        if (!positionFrozen) {
            vx += jx * inverseMass;
            vy += jy * inverseMass;
        }
        if (!rotationFrozen) {
            w += (rx * jy - ry * jx) * inverseInertia;
        }
    }

    private static void checkFinite(String field, double x, double y) {
        if (!Double.isFinite(x) || !Double.isFinite(y)) {
            throw new IllegalArgumentException(field + " must be finite but was (" + x + ", " + y + ")");
        }
    }

    @Override
    public String toString() {
        return "body " + id + " (" + type().name().toLowerCase(Locale.ROOT) + " " + shape.kind() + ")";
    }

    /** The read-only view: delegates reads, has no way to write. */
    private final class View implements BodyView {
        @Override
        public int id() {
            return id;
        }

        @Override
        public BodyType type() {
            return Body.this.type();
        }

        @Override
        public Shape shape() {
            return shape;
        }

        @Override
        public Transform transform() {
            return Body.this.transform();
        }

        @Override
        public Vec2 position() {
            return Body.this.position();
        }

        @Override
        public double angle() {
            return angle;
        }

        @Override
        public Vec2 centerOfMass() {
            return Body.this.centerOfMass();
        }

        @Override
        public Vec2 velocity() {
            return Body.this.velocity();
        }

        @Override
        public double angularVelocity() {
            return w;
        }

        @Override
        public double mass() {
            return mass;
        }

        @Override
        public double inertia() {
            return inertia;
        }

        @Override
        public int tags() {
            return tags;
        }

        @Override
        public int canCollideWith() {
            return canCollideWith;
        }

        @Override
        public boolean isIntangible() {
            return intangible;
        }

        @Override
        public boolean isPositionFrozen() {
            return positionFrozen;
        }

        @Override
        public boolean isRotationFrozen() {
            return rotationFrozen;
        }

        @Override
        public Object userData() {
            return userData;
        }

        @Override
        public String toString() {
            return "view of " + Body.this;
        }
    }
}
