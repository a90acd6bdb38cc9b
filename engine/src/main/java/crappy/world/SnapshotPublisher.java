package crappy.world;

import crappy.dynamics.Body;
import crappy.dynamics.BodyType;
import crappy.dynamics.Connector;
import crappy.dynamics.Joint;
import crappy.dynamics.JointKind;
import crappy.geometry.Shape;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Publishes the end-of-update state for other threads without allocating on the simulation
 * thread: {@link #publish} copies primitive values into reused staging arrays under a short lock;
 * {@link #latest} builds the immutable {@link WorldSnapshot} from them on the reader's thread, only
 * when asked, and caches it until the next publish. Readers therefore always see one complete
 * update, never a mixture. After an update only the bodies it may have changed are copied
 * ({@link UpdatedBodies}); everything is copied again when the body list changed. Each body's slot
 * remembers the version it was last copied in, so that a reader's {@link BodyStates} read again
 * takes only the bodies restaged since its last read (static and sleeping bodies stay as they were).
 */
final class SnapshotPublisher {
    private static final int BODY_DOUBLES = 10;
    private static final int BODY_INTS = 4;
    private static final int CONNECTOR_DOUBLES = 7;
    private static final int CONNECTOR_INTS = 3;
    private static final int JOINT_DOUBLES = 4;
    private static final int JOINT_INTS = 4;
    private static final JointKind[] KINDS = JointKind.values();
    private static final BodyType[] TYPES = BodyType.values();

    private final Object lock = new Object();
    private long updateCount;
    private double time;
    private long stateHash;
    private int bodyCount;
    private double[] bodyDoubles = new double[0];
    private int[] bodyInts = new int[0];
    private Shape[] shapes = new Shape[0];
    /** Per body slot, the {@link #version} it was last staged in. */
    private long[] stagedAt = new long[0];
    /** The version of the last copy of every body (the body list as it is now). */
    private long bodiesStagedAt;
    private int connectorCount;
    private double[] connectorDoubles = new double[0];
    private int[] connectorInts = new int[0];
    private int jointCount;
    private double[] jointDoubles = new double[0];
    private int[] jointInts = new int[0];
    private long seenBodiesVersion = -1;
    private long version;
    private long cachedVersion = -1;
    private WorldSnapshot cached;

    /** Copies the state of {@code bodies}, {@code connectors} and {@code joints} (all in id order) as the latest. */
    void publish(long count, double simulatedTime, long hash, List<Body> bodies, List<Connector> connectors,
            List<Joint> joints) {
        publish(count, simulatedTime, hash, bodies, connectors, joints, -1, null);
    }

    /**
     * As {@link #publish(long, double, long, List, List, List)}, copying only the {@code updated}
     * bodies while {@code bodiesVersion} ({@link crappy.dynamics.Dynamics#bodiesVersion()}) is the
     * one of the last full copy; {@code updated} null copies everything.
     */
    void publish(long count, double simulatedTime, long hash, List<Body> bodies, List<Connector> connectors,
            List<Joint> joints, long bodiesVersion, UpdatedBodies updated) {
        synchronized (lock) {
            updateCount = count;
            time = simulatedTime;
            stateHash = hash;
            if (updated != null && bodiesVersion == seenBodiesVersion) {
                for (int i = 0, n = updated.count(); i < n; i++) {
                    Body b = updated.get(i);
                    // a body's slot is its index: the body list is as it was at the last full copy
                    stageBody(b.index(), b);
                }
            } else {
                stageBodies(bodies);
                seenBodiesVersion = updated == null ? -1 : bodiesVersion;
            }
            stageConnectors(connectors);
            stageJoints(joints);
            version++;
        }
    }

    private void stageBodies(List<Body> bodies) {
        int n = bodies.size();
        if (shapes.length < n) {
            int capacity = Math.max(n, 2 * shapes.length);
            shapes = new Shape[capacity];
            stagedAt = new long[capacity];
            bodyDoubles = new double[capacity * BODY_DOUBLES];
            bodyInts = new int[capacity * BODY_INTS];
        }
        for (int i = 0; i < n; i++) {
            stageBody(i, bodies.get(i));
        }
        bodiesStagedAt = version + 1;
        Arrays.fill(shapes, n, bodyCount > n ? bodyCount : n, null);
        bodyCount = n;
    }

    private void stageBody(int i, Body b) {
        int d = i * BODY_DOUBLES;
        bodyDoubles[d] = b.positionX();
        bodyDoubles[d + 1] = b.positionY();
        bodyDoubles[d + 2] = b.angle();
        bodyDoubles[d + 3] = b.angleCos();
        bodyDoubles[d + 4] = b.angleSin();
        bodyDoubles[d + 5] = b.velocityX();
        bodyDoubles[d + 6] = b.velocityY();
        bodyDoubles[d + 7] = b.angularVelocity();
        bodyDoubles[d + 8] = b.centerOfMassX();
        bodyDoubles[d + 9] = b.centerOfMassY();
        int k = i * BODY_INTS;
        bodyInts[k] = b.id();
        bodyInts[k + 1] = b.tags();
        bodyInts[k + 2] = b.canCollideWith();
        bodyInts[k + 3] = b.type().ordinal() | (b.isIntangible() ? 4 : 0) | (b.isPositionFrozen() ? 8 : 0)
                | (b.isRotationFrozen() ? 16 : 0) | (b.isAsleep() ? 32 : 0);
        shapes[i] = b.shape();
        stagedAt[i] = version + 1;
    }

    private void stageConnectors(List<Connector> connectors) {
        int n = connectors.size();
        if (connectorInts.length < n * CONNECTOR_INTS) {
            int capacity = Math.max(n, 2 * connectorInts.length / CONNECTOR_INTS);
            connectorDoubles = new double[capacity * CONNECTOR_DOUBLES];
            connectorInts = new int[capacity * CONNECTOR_INTS];
        }
        for (int i = 0; i < n; i++) {
            Connector c = connectors.get(i);
            int d = i * CONNECTOR_DOUBLES;
            connectorDoubles[d] = c.worldAnchorAX();
            connectorDoubles[d + 1] = c.worldAnchorAY();
            connectorDoubles[d + 2] = c.worldAnchorBX();
            connectorDoubles[d + 3] = c.worldAnchorBY();
            connectorDoubles[d + 4] = c.naturalLength();
            connectorDoubles[d + 5] = c.length();
            connectorDoubles[d + 6] = c.tension();
            int k = i * CONNECTOR_INTS;
            connectorInts[k] = c.id();
            connectorInts[k + 1] = c.bodyA().id();
            connectorInts[k + 2] = c.bodyB().id();
        }
        connectorCount = n;
    }

    private void stageJoints(List<Joint> joints) {
        int n = joints.size();
        if (jointInts.length < n * JOINT_INTS) {
            int capacity = Math.max(n, 2 * jointInts.length / JOINT_INTS);
            jointDoubles = new double[capacity * JOINT_DOUBLES];
            jointInts = new int[capacity * JOINT_INTS];
        }
        for (int i = 0; i < n; i++) {
            Joint j = joints.get(i);
            int d = i * JOINT_DOUBLES;
            jointDoubles[d] = j.worldAnchorAX();
            jointDoubles[d + 1] = j.worldAnchorAY();
            jointDoubles[d + 2] = j.worldAnchorBX();
            jointDoubles[d + 3] = j.worldAnchorBY();
            int k = i * JOINT_INTS;
            jointInts[k] = j.id();
            jointInts[k + 1] = j.kind().ordinal();
            jointInts[k + 2] = j.bodyA().id();
            jointInts[k + 3] = j.bodyB().id();
        }
        jointCount = n;
    }

    /**
     * Copies the moving state of the latest published update into {@code into}: the values
     * {@link #latest} holds. A read-out that last read this publisher with the same body list
     * already holds every body not restaged since, so only the others are copied.
     */
    void read(BodyStates into) {
        synchronized (lock) {
            if (into.source == this && into.sourceBodies == bodiesStagedAt) {
                into.resizeLinks(connectorCount, jointCount);
                for (int i = 0; i < bodyCount; i++) {
                    if (stagedAt[i] > into.sourceVersion) {
                        readBody(i, into);
                    }
                }
            } else {
                into.resize(bodyCount, connectorCount, jointCount);
                for (int i = 0; i < bodyCount; i++) {
                    readBody(i, into);
                }
            }
            for (int c = 0; c < connectorCount; c++) {
                System.arraycopy(connectorDoubles, c * CONNECTOR_DOUBLES, into.connectorDoubles,
                        c * BodyStates.CONNECTOR_DOUBLES, BodyStates.CONNECTOR_DOUBLES);
            }
            System.arraycopy(jointDoubles, 0, into.jointDoubles, 0, jointCount * JOINT_DOUBLES);
            System.arraycopy(jointInts, 0, into.jointInts, 0, jointCount * JOINT_INTS);
            into.readFrom(this, version, bodiesStagedAt);
        }
    }

    private void readBody(int i, BodyStates into) {
        int d = i * BODY_DOUBLES;
        int k = i * BODY_INTS;
        int o = i * BodyStates.BODY_DOUBLES;
        into.bodyDoubles[o] = bodyDoubles[d];
        into.bodyDoubles[o + 1] = bodyDoubles[d + 1];
        into.bodyDoubles[o + 2] = bodyDoubles[d + 2];
        into.bodyDoubles[o + 3] = bodyDoubles[d + 5];
        into.bodyDoubles[o + 4] = bodyDoubles[d + 6];
        into.bodyDoubles[o + 5] = bodyDoubles[d + 7];
        int m = i * BodyStates.BODY_INTS;
        into.bodyInts[m] = bodyInts[k];
        into.bodyInts[m + 1] = bodyInts[k + 3] & 3;
        into.bodyInts[m + 2] = bodyInts[k + 1];
        // A body keeps its (immutable, shared) shape: stored only when it differs, a read skips
        // the reference store's type check and GC barrier for every body of every update.
        if (into.shapes[i] != shapes[i]) {
            into.shapes[i] = shapes[i];
        }
    }

    /** The latest published state as an immutable snapshot (the same object until the next publish). */
    WorldSnapshot latest() {
        synchronized (lock) {
            if (cachedVersion != version) {
                cached = build();
                cachedVersion = version;
            }
            return cached;
        }
    }

    private WorldSnapshot build() {
        List<BodySnapshot> bodies = new ArrayList<>(bodyCount);
        for (int i = 0; i < bodyCount; i++) {
            int d = i * BODY_DOUBLES;
            int k = i * BODY_INTS;
            int flags = bodyInts[k + 3];
            bodies.add(new BodySnapshot(bodyInts[k], TYPES[flags & 3], shapes[i], bodyDoubles[d], bodyDoubles[d + 1],
                    bodyDoubles[d + 2], bodyDoubles[d + 3], bodyDoubles[d + 4], bodyDoubles[d + 5],
                    bodyDoubles[d + 6], bodyDoubles[d + 7], bodyDoubles[d + 8], bodyDoubles[d + 9], bodyInts[k + 1],
                    bodyInts[k + 2], (flags & 4) != 0, (flags & 8) != 0, (flags & 16) != 0,
                    (flags & 32) != 0));
        }
        List<ConnectorSnapshot> connectors = new ArrayList<>(connectorCount);
        for (int i = 0; i < connectorCount; i++) {
            int d = i * CONNECTOR_DOUBLES;
            int k = i * CONNECTOR_INTS;
            connectors.add(new ConnectorSnapshot(connectorInts[k], connectorInts[k + 1], connectorInts[k + 2],
                    connectorDoubles[d], connectorDoubles[d + 1], connectorDoubles[d + 2], connectorDoubles[d + 3],
                    connectorDoubles[d + 4], connectorDoubles[d + 5], connectorDoubles[d + 6]));
        }
        List<JointSnapshot> joints = new ArrayList<>(jointCount);
        for (int i = 0; i < jointCount; i++) {
            int d = i * JOINT_DOUBLES;
            int k = i * JOINT_INTS;
            joints.add(new JointSnapshot(jointInts[k], KINDS[jointInts[k + 1]], jointInts[k + 2], jointInts[k + 3],
                    jointDoubles[d], jointDoubles[d + 1], jointDoubles[d + 2], jointDoubles[d + 3]));
        }
        return new WorldSnapshot(updateCount, time, stateHash, bodies, connectors, joints);
    }
}
