package crappy.collision;

import crappy.geometry.PolygonShape;
import crappy.math.Vec2;

/**
 * Scratch: a convex polygon's vertices and outward face normals in world space (face i runs from
 * vertex i to vertex i+1). A segment is the two-vertex polygon [start, end] with face 0 facing
 * -normal and face 1 facing +normal, which lets the polygon routines collide lines from both sides.
 * Reused between calls; grows only for a polygon with more vertices than seen so far.
 *
 * <p>Layout: vertex i's x, y and face i's normal x, y sit together in one array at {@code 4 * i},
 * so a box is 128 bytes in one array: the narrow phase, which meets each body's polygon once per
 * iteration after the solver has moved everything else through the cache, reads two or three
 * cache lines of it rather than one or two of each of four arrays.
 */
final class WorldPolygon {
    int count;
    private double[] values = NONE;
    private static final double[] NONE = {};
    double centroidX;
    double centroidY;
    /**
     * For an edge: which ends meet a neighbouring edge smoothly (bit {@link #SMOOTH_START}, bit
     * {@link #SMOOTH_END}); the narrow phase makes no end contact there. Set after {@link #setSegment}.
     */
    int smoothEnds;

    static final int SMOOTH_START = 1;
    static final int SMOOTH_END = 2;

    double x(int i) {
        return values[4 * i];
    }

    double y(int i) {
        return values[4 * i + 1];
    }

    double nx(int i) {
        return values[4 * i + 2];
    }

    double ny(int i) {
        return values[4 * i + 3];
    }

    private void put(int i, double vx, double vy, double fnx, double fny) {
        int at = 4 * i;
        values[at] = vx;
        values[at + 1] = vy;
        values[at + 2] = fnx;
        values[at + 3] = fny;
    }

    private void ensure(int n) {
        reserve(n);
        count = n;
    }

    /** Room for a polygon of {@code n} vertices, so placing one later does not allocate. */
    void reserve(int n) {
        if (values.length < 4 * n) {
            values = new double[4 * n];
        }
    }

    void set(PolygonShape p, Pose t) {
        double c = t.cos;
        double s = t.sin;
        double px = t.x;
        double py = t.y;
        ensure(p.vertexCount());
        for (int i = 0; i < count; i++) {
            double lx = p.vertexX(i);
            double ly = p.vertexY(i);
            double lnx = p.normalX(i);
            double lny = p.normalY(i);
            put(i, c * lx - s * ly + px, s * lx + c * ly + py, c * lnx - s * lny, s * lnx + c * lny);
        }
        Vec2 lc = p.centroid();
        centroidX = c * lc.x() - s * lc.y() + px;
        centroidY = s * lc.x() + c * lc.y() + py;
    }

    void setSegment(Vec2 start, Vec2 end, Pose t) {
        ensure(2);
        smoothEnds = 0;
        double c = t.cos;
        double s = t.sin;
        double px = t.x;
        double py = t.y;
        double x0 = c * start.x() - s * start.y() + px;
        double y0 = s * start.x() + c * start.y() + py;
        double x1 = c * end.x() - s * end.y() + px;
        double y1 = s * end.x() + c * end.y() + py;
        double dx = x1 - x0;
        double dy = y1 - y0;
        double len = Math.sqrt(dx * dx + dy * dy);
        // face normal n = direction rotated anticlockwise; face 0 (start -> end) faces -n
        double fnx = -dy / len;
        double fny = dx / len;
        put(0, x0, y0, -fnx, -fny);
        put(1, x1, y1, fnx, fny);
        centroidX = 0.5 * (x0 + x1);
        centroidY = 0.5 * (y0 + y1);
    }
}
