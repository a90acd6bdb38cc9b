package crappy.collision;

/**
 * The contact between two shapes A and B (A the lower body id): a normal pointing from A to B and
 * up to two points. Two points for face contact, so a box rests on both bottom corners rather than
 * on its centre. Each point has its world position (midway between the two surfaces), its
 * separation along the normal (negative = overlapping, positive = a speculative contact that is
 * not yet touching) and a feature id naming the pair of features that made it, which stays the
 * same while those features stay in contact, so impulses can be carried over (warm starting).
 *
 * <p>Mutable and reused: the narrow phase overwrites it on every call.
 */
public final class Manifold {
    public static final int MAX_POINTS = 2;

    int pointCount;
    double normalX;
    double normalY;
    final double[] pointX = new double[MAX_POINTS];
    final double[] pointY = new double[MAX_POINTS];
    final double[] separation = new double[MAX_POINTS];
    final int[] featureId = new int[MAX_POINTS];
    /** True for a point that is a vertex of one shape on the other's face: a material point of both. */
    final boolean[] vertexPoint = new boolean[MAX_POINTS];

    void clear() {
        pointCount = 0;
    }

    void setNormal(double nx, double ny) {
        normalX = nx;
        normalY = ny;
    }

    void addPoint(double x, double y, double sep, int id) {
        pointX[pointCount] = x;
        pointY[pointCount] = y;
        separation[pointCount] = sep;
        featureId[pointCount] = id;
        vertexPoint[pointCount] = false;
        pointCount++;
    }

    /** Makes the normal point the other way (from B to A), for when a routine ran with the shapes swapped. */
    void flip() {
        normalX = -normalX;
        normalY = -normalY;
        for (int i = 0; i < pointCount; i++) {
            featureId[i] ^= FLIPPED;
        }
    }

    /** Feature-id bit set when the contact was computed with the shapes swapped. */
    static final int FLIPPED = 1 << 30;

    public int pointCount() {
        return pointCount;
    }

    public double normalX() {
        return normalX;
    }

    public double normalY() {
        return normalY;
    }

    public double pointX(int i) {
        return pointX[i];
    }

    public double pointY(int i) {
        return pointY[i];
    }

    public double separation(int i) {
        return separation[i];
    }

    public int featureId(int i) {
        return featureId[i];
    }

    /**
     * Whether point i is a vertex resting on a face (not a circle or a clipped point), so that it
     * moves with both bodies until they slide; the solver anchors static friction only to these.
     */
    public boolean isVertexPoint(int i) {
        return vertexPoint[i];
    }

    /** The most negative separation, or +∞ without points. */
    public double deepest() {
        double d = Double.POSITIVE_INFINITY;
        for (int i = 0; i < pointCount; i++) {
            d = Math.min(d, separation[i]);
        }
        return d;
    }
}
