package crappy.collision;

import crappy.geometry.PolygonShape;
import crappy.math.Vec2;

/**
 * Scratch: a convex polygon's vertices and outward face normals in world space (face i runs from
 * vertex i to vertex i+1). A segment is the two-vertex polygon [start, end] with face 0 facing
 * -normal and face 1 facing +normal, which lets the polygon routines collide lines from both sides.
 * Reused between calls; grows only for a polygon with more vertices than seen so far.
 */
final class WorldPolygon {
    int count;
    double[] x = new double[8];
    double[] y = new double[8];
    double[] nx = new double[8];
    double[] ny = new double[8];
    double centroidX;
    double centroidY;
    /**
     * For an edge: which ends meet a neighbouring edge smoothly (bit {@link #SMOOTH_START}, bit
     * {@link #SMOOTH_END}); the narrow phase makes no end contact there. Set after {@link #setSegment}.
     */
    int smoothEnds;

    static final int SMOOTH_START = 1;
    static final int SMOOTH_END = 2;

    private void ensure(int n) {
        reserve(n);
        count = n;
    }

    /** Room for a polygon of {@code n} vertices, so placing one later does not allocate. */
    void reserve(int n) {
        if (x.length < n) {
            x = new double[n];
            y = new double[n];
            nx = new double[n];
            ny = new double[n];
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
            x[i] = c * lx - s * ly + px;
            y[i] = s * lx + c * ly + py;
            nx[i] = c * p.normalX(i) - s * p.normalY(i);
            ny[i] = s * p.normalX(i) + c * p.normalY(i);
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
        x[0] = c * start.x() - s * start.y() + px;
        y[0] = s * start.x() + c * start.y() + py;
        x[1] = c * end.x() - s * end.y() + px;
        y[1] = s * end.x() + c * end.y() + py;
        double dx = x[1] - x[0];
        double dy = y[1] - y[0];
        double len = Math.sqrt(dx * dx + dy * dy);
        // face normal n = direction rotated anticlockwise; face 0 (start -> end) faces -n
        double fnx = -dy / len;
        double fny = dx / len;
        nx[0] = -fnx;
        ny[0] = -fny;
        nx[1] = fnx;
        ny[1] = fny;
        centroidX = 0.5 * (x[0] + x[1]);
        centroidY = 0.5 * (y[0] + y[1]);
    }
}
