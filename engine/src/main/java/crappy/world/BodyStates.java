package crappy.world;

import crappy.dynamics.BodyType;
import crappy.dynamics.JointKind;
import crappy.geometry.Shape;
import java.util.Arrays;

/**
 * A reusable read-out of the moving state of the last published update: each body's id, type,
 * tags, shape, pose and velocities, each connector's and each joint's anchors, in arrays that
 * grow but are never reallocated once big enough (shapes are immutable and shared, not copied). {@link World#readBodies} fills it with exactly the values
 * {@link World#snapshot()} would hold, without building a snapshot object per body, for readers
 * that visit every update (the trace recorder). Not thread-safe: one reader owns one instance.
 */
public final class BodyStates {
    private static final BodyType[] TYPES = BodyType.values();
    private static final JointKind[] KINDS = JointKind.values();
    static final int BODY_DOUBLES = 6;
    static final int BODY_INTS = 3;
    static final int JOINT_DOUBLES = 4;
    static final int JOINT_INTS = 4;
    static final int CONNECTOR_DOUBLES = 4;

    int bodyCount;
    double[] bodyDoubles = new double[0];
    int[] bodyInts = new int[0];
    Shape[] shapes = new Shape[0];
    int connectorCount;
    double[] connectorDoubles = new double[0];
    int jointCount;
    double[] jointDoubles = new double[0];
    int[] jointInts = new int[0];
    /**
     * What the bodies were last read from: the publisher (null after {@link #copy}), its version
     * then and the version of its last copy of every body. A read from the same publisher with
     * the same body list copies only the bodies restaged since ({@code SnapshotPublisher#read}).
     */
    Object source;
    long sourceVersion;
    long sourceBodies;

    /** Makes room for the bodies, connectors and joints, keeping the arrays when big enough. */
    void resize(int bodies, int connectors, int joints) {
        if (bodyInts.length < bodies * BODY_INTS) {
            bodyDoubles = new double[bodies * BODY_DOUBLES];
            bodyInts = new int[bodies * BODY_INTS];
            shapes = new Shape[bodies];
        } else if (bodies < bodyCount) {
            Arrays.fill(shapes, bodies, bodyCount, null); // the removed bodies' shapes are not held on to
        }
        bodyCount = bodies;
        resizeLinks(connectors, joints);
    }

    /** Makes room for the connectors and joints, keeping the arrays when big enough (the bodies as they are). */
    void resizeLinks(int connectors, int joints) {
        if (connectorDoubles.length < connectors * CONNECTOR_DOUBLES) {
            connectorDoubles = new double[connectors * CONNECTOR_DOUBLES];
        }
        connectorCount = connectors;
        if (jointInts.length < joints * JOINT_INTS) {
            jointDoubles = new double[joints * JOINT_DOUBLES];
            jointInts = new int[joints * JOINT_INTS];
        }
        jointCount = joints;
    }

    /** Records what this read-out now holds: {@code publisher}'s state of {@code version}, bodies of {@code bodies}. */
    void readFrom(Object publisher, long version, long bodies) {
        source = publisher;
        sourceVersion = version;
        sourceBodies = bodies;
    }

    /** Copies the moving state of {@code snapshot}, as {@link World#readBodies} does of the latest one. */
    public void copy(WorldSnapshot snapshot) {
        source = null;
        resize(snapshot.bodies().size(), snapshot.connectors().size(), snapshot.joints().size());
        for (int i = 0; i < bodyCount; i++) {
            BodySnapshot b = snapshot.bodies().get(i);
            int d = i * BODY_DOUBLES;
            bodyDoubles[d] = b.x();
            bodyDoubles[d + 1] = b.y();
            bodyDoubles[d + 2] = b.angle();
            bodyDoubles[d + 3] = b.vx();
            bodyDoubles[d + 4] = b.vy();
            bodyDoubles[d + 5] = b.w();
            int k = i * BODY_INTS;
            bodyInts[k] = b.id();
            bodyInts[k + 1] = b.type().ordinal();
            bodyInts[k + 2] = b.tags();
            shapes[i] = b.shape();
        }
        for (int c = 0; c < connectorCount; c++) {
            ConnectorSnapshot s = snapshot.connectors().get(c);
            int d = c * CONNECTOR_DOUBLES;
            connectorDoubles[d] = s.anchorAx();
            connectorDoubles[d + 1] = s.anchorAy();
            connectorDoubles[d + 2] = s.anchorBx();
            connectorDoubles[d + 3] = s.anchorBy();
        }
        for (int j = 0; j < jointCount; j++) {
            JointSnapshot s = snapshot.joints().get(j);
            int d = j * JOINT_DOUBLES;
            jointDoubles[d] = s.anchorAx();
            jointDoubles[d + 1] = s.anchorAy();
            jointDoubles[d + 2] = s.anchorBx();
            jointDoubles[d + 3] = s.anchorBy();
            int k = j * JOINT_INTS;
            jointInts[k] = s.id();
            jointInts[k + 1] = s.kind().ordinal();
            jointInts[k + 2] = s.bodyA();
            jointInts[k + 3] = s.bodyB();
        }
    }

    /** Bodies read, in id order. */
    public int bodyCount() {
        return bodyCount;
    }

    public int id(int i) {
        return bodyInts[i * BODY_INTS];
    }

    public BodyType type(int i) {
        return TYPES[bodyInts[i * BODY_INTS + 1]];
    }

    public int tags(int i) {
        return bodyInts[i * BODY_INTS + 2];
    }

    /** The body's shape (in its own frame), as {@link BodySnapshot#shape()}. */
    public Shape shape(int i) {
        return shapes[i];
    }

    /** World x of the body origin, as {@link BodySnapshot#x()}. */
    public double x(int i) {
        return bodyDoubles[i * BODY_DOUBLES];
    }

    public double y(int i) {
        return bodyDoubles[i * BODY_DOUBLES + 1];
    }

    public double angle(int i) {
        return bodyDoubles[i * BODY_DOUBLES + 2];
    }

    public double vx(int i) {
        return bodyDoubles[i * BODY_DOUBLES + 3];
    }

    public double vy(int i) {
        return bodyDoubles[i * BODY_DOUBLES + 4];
    }

    /** Angular velocity, as {@link BodySnapshot#w()}. */
    public double w(int i) {
        return bodyDoubles[i * BODY_DOUBLES + 5];
    }

    /** Connectors read, in id order. */
    public int connectorCount() {
        return connectorCount;
    }

    /** World anchors, as {@link ConnectorSnapshot#anchorAx()} and the others. */
    public double connectorAnchorAx(int c) {
        return connectorDoubles[c * CONNECTOR_DOUBLES];
    }

    public double connectorAnchorAy(int c) {
        return connectorDoubles[c * CONNECTOR_DOUBLES + 1];
    }

    public double connectorAnchorBx(int c) {
        return connectorDoubles[c * CONNECTOR_DOUBLES + 2];
    }

    public double connectorAnchorBy(int c) {
        return connectorDoubles[c * CONNECTOR_DOUBLES + 3];
    }

    /** Joints read, in id order. */
    public int jointCount() {
        return jointCount;
    }

    public int jointId(int j) {
        return jointInts[j * JOINT_INTS];
    }

    public JointKind jointKind(int j) {
        return KINDS[jointInts[j * JOINT_INTS + 1]];
    }

    public int jointBodyA(int j) {
        return jointInts[j * JOINT_INTS + 2];
    }

    public int jointBodyB(int j) {
        return jointInts[j * JOINT_INTS + 3];
    }

    /** World anchors, as {@link JointSnapshot#anchorAx()} and the others. */
    public double jointAnchorAx(int j) {
        return jointDoubles[j * JOINT_DOUBLES];
    }

    public double jointAnchorAy(int j) {
        return jointDoubles[j * JOINT_DOUBLES + 1];
    }

    public double jointAnchorBx(int j) {
        return jointDoubles[j * JOINT_DOUBLES + 2];
    }

    public double jointAnchorBy(int j) {
        return jointDoubles[j * JOINT_DOUBLES + 3];
    }
}
