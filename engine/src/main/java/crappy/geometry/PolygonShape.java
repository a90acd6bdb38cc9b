package crappy.geometry;

import crappy.math.Rot;
import crappy.math.Transform;
import crappy.math.Vec2;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;

/**
 * A convex polygon (body-local), stored anticlockwise. Concave, self-intersecting, collinear and
 * coincident vertex lists are rejected rather than handled approximately: an engine that accepts them
 * must fall back to an approximation such as a bounding circle, and a polygon collided as a circle
 * rests on its centroid instead of its face.
 *
 * <p>Vertices and outward face normals are also kept in primitive arrays so the narrow phase can
 * read them without allocating ({@link #vertexX(int)} etc.).
 */
public final class PolygonShape implements Shape {
    /** Turns whose sine is below this are treated as straight (collinear vertices). */
    private static final double COLLINEAR_SINE = 1e-9;

    private final double[] xs;
    private final double[] ys;
    private final double[] nxs;
    private final double[] nys;
    private final List<Vec2> vertices;
    private final List<Vec2> normals;
    private final double area;
    private final Vec2 centroid;
    /** Polar second moment of area about the centroid: inertia about the centroid at density 1. */
    private final double unitInertiaAboutCentroid;
    private final double incircleRadius;

    private PolygonShape(double[] xs, double[] ys) {
        int n = xs.length;
        this.xs = xs;
        this.ys = ys;
        this.nxs = new double[n];
        this.nys = new double[n];
        List<Vec2> vs = new ArrayList<>(n);
        List<Vec2> ns = new ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            int j = (i + 1) % n;
            double ex = xs[j] - xs[i];
            double ey = ys[j] - ys[i];
            double len = Math.sqrt(ex * ex + ey * ey);
            nxs[i] = ey / len; // edge rotated clockwise: outward for an anticlockwise polygon
            nys[i] = -ex / len;
            vs.add(new Vec2(xs[i], ys[i]));
            ns.add(new Vec2(nxs[i], nys[i]));
        }
        this.vertices = Collections.unmodifiableList(vs);
        this.normals = Collections.unmodifiableList(ns);

        // Triangle fan from the vertex mean (not from the origin), one triangle per face, so shapes
        // far from the origin keep their precision and symmetric shapes get an exactly symmetric
        // centroid (a box's opposite faces cancel term by term). For a triangle (0, e1, e2): area
        // D/2, centroid (e1+e2)/3, polar second moment about 0 = D/12 (e1·e1 + e1·e2 + e2·e2),
        // where D = e1 × e2.
        double refX = 0.0;
        double refY = 0.0;
        for (int i = 0; i < n; i++) {
            refX += xs[i];
            refY += ys[i];
        }
        refX /= n;
        refY /= n;
        double sumArea = 0.0;
        double sumCx = 0.0;
        double sumCy = 0.0;
        double sumJ = 0.0;
        for (int i = 0; i < n; i++) {
            int j = (i + 1) % n;
            double e1x = xs[i] - refX;
            double e1y = ys[i] - refY;
            double e2x = xs[j] - refX;
            double e2y = ys[j] - refY;
            double d = e1x * e2y - e1y * e2x;
            double triArea = 0.5 * d;
            sumArea += triArea;
            sumCx += triArea * (e1x + e2x) / 3.0;
            sumCy += triArea * (e1y + e2y) / 3.0;
            sumJ += d / 12.0 * (e1x * e1x + e1y * e1y + e1x * e2x + e1y * e2y + e2x * e2x + e2y * e2y);
        }
        double cRelX = sumCx / sumArea;
        double cRelY = sumCy / sumArea;
        this.area = sumArea;
        this.centroid = new Vec2(refX + cRelX, refY + cRelY);
        this.unitInertiaAboutCentroid = sumJ - sumArea * (cRelX * cRelX + cRelY * cRelY);
        double r = Double.POSITIVE_INFINITY;
        for (int i = 0; i < n; i++) {
            r = Math.min(r, nxs[i] * (xs[i] - centroid.x()) + nys[i] * (ys[i] - centroid.y()));
        }
        this.incircleRadius = r;
    }

    /**
     * The convex polygon through {@code vertices} in either winding (stored anticlockwise).
     *
     * @throws IllegalArgumentException for fewer than 3 vertices, null or non-finite vertices,
     *     coincident vertices, collinear neighbours, zero area, or a concave or self-intersecting
     *     outline; the message names the offending vertex index (as given) and its value
     */
    public static PolygonShape of(List<Vec2> vertices) {
        if (vertices == null || vertices.size() < 3) {
            throw new IllegalArgumentException("polygon vertices must number at least 3 but were "
                    + (vertices == null ? "null" : vertices.size() + ": " + vertices));
        }
        int n = vertices.size();
        for (int i = 0; i < n; i++) {
            ShapeChecks.finitePoint("polygon vertices[" + i + "]", vertices.get(i));
        }
        for (int i = 0; i < n; i++) {
            for (int j = i + 1; j < n; j++) {
                if (vertices.get(i).equals(vertices.get(j))) {
                    throw new IllegalArgumentException("polygon vertices[" + i + "] and vertices[" + j
                            + "] must differ but both were " + vertices.get(i));
                }
            }
        }
        int[] order = anticlockwiseOrder(vertices);
        double[] xs = new double[n];
        double[] ys = new double[n];
        for (int k = 0; k < n; k++) {
            xs[k] = vertices.get(order[k]).x();
            ys[k] = vertices.get(order[k]).y();
        }
        checkTurns(xs, ys, order, vertices);
        checkConvex(xs, ys, order, vertices);
        return new PolygonShape(xs, ys);
    }

    /** An axis-aligned box centred on the origin. */
    public static PolygonShape box(double halfWidth, double halfHeight) {
        return box(halfWidth, halfHeight, Vec2.ZERO, 0.0);
    }

    /** A box of the given half extents, rotated by {@code angle} and centred on {@code center}. */
    public static PolygonShape box(double halfWidth, double halfHeight, Vec2 center, double angle) {
        ShapeChecks.positive("box halfWidth", halfWidth);
        ShapeChecks.positive("box halfHeight", halfHeight);
        ShapeChecks.finitePoint("box center", center);
        if (!Double.isFinite(angle)) {
            throw new IllegalArgumentException("box angle must be finite but was " + angle);
        }
        Transform t = new Transform(center, Rot.of(angle));
        return of(List.of(
                t.apply(new Vec2(-halfWidth, -halfHeight)),
                t.apply(new Vec2(halfWidth, -halfHeight)),
                t.apply(new Vec2(halfWidth, halfHeight)),
                t.apply(new Vec2(-halfWidth, halfHeight))));
    }

    private static int[] anticlockwiseOrder(List<Vec2> vertices) {
        int n = vertices.size();
        double twiceArea = 0.0;
        Vec2 o = vertices.get(0);
        for (int i = 1; i + 1 < n; i++) {
            twiceArea += vertices.get(i).minus(o).cross(vertices.get(i + 1).minus(o));
        }
        if (!(twiceArea != 0.0)) {
            throw new IllegalArgumentException("polygon area must be > 0 but was 0 for vertices " + vertices);
        }
        int[] order = new int[n];
        for (int k = 0; k < n; k++) {
            order[k] = twiceArea > 0 ? k : (n - k) % n;
        }
        return order;
    }

    private static void checkTurns(double[] xs, double[] ys, int[] order, List<Vec2> given) {
        int n = xs.length;
        for (int k = 0; k < n; k++) {
            int prev = (k + n - 1) % n;
            int next = (k + 1) % n;
            double ax = xs[k] - xs[prev];
            double ay = ys[k] - ys[prev];
            double bx = xs[next] - xs[k];
            double by = ys[next] - ys[k];
            double sine = (ax * by - ay * bx) / (Math.sqrt(ax * ax + ay * ay) * Math.sqrt(bx * bx + by * by));
            if (Math.abs(sine) <= COLLINEAR_SINE) {
                throw new IllegalArgumentException("polygon vertices[" + order[k] + "] = " + given.get(order[k])
                        + " must not be collinear with its neighbours");
            }
            if (sine < 0) {
                throw new IllegalArgumentException("polygon must be convex but is concave at vertices["
                        + order[k] + "] = " + given.get(order[k]) + "; split it into convex parts");
            }
        }
    }

    /** Every vertex strictly inside every edge's half-plane: rules out star-shaped outlines that turn one way. */
    private static void checkConvex(double[] xs, double[] ys, int[] order, List<Vec2> given) {
        int n = xs.length;
        for (int i = 0; i < n; i++) {
            int j = (i + 1) % n;
            double ex = xs[j] - xs[i];
            double ey = ys[j] - ys[i];
            for (int k = 0; k < n; k++) {
                if (k == i || k == j) {
                    continue;
                }
                if (!(ex * (ys[k] - ys[i]) - ey * (xs[k] - xs[i]) > 0.0)) {
                    throw new IllegalArgumentException("polygon must be convex and simple but vertices["
                            + order[k] + "] = " + given.get(order[k]) + " lies outside the edge from vertices["
                            + order[i] + "] to vertices[" + order[j] + "]");
                }
            }
        }
    }

    public List<Vec2> vertices() {
        return vertices;
    }

    /** Outward unit normal of the face from vertex i to vertex i+1. */
    public List<Vec2> normals() {
        return normals;
    }

    public Vec2 centroid() {
        return centroid;
    }

    public double area() {
        return area;
    }

    /** The largest circle about the centroid inside the polygon: the distance to its nearest face line. */
    public double incircleRadius() {
        return incircleRadius;
    }

    public int vertexCount() {
        return xs.length;
    }

    public double vertexX(int i) {
        return xs[i];
    }

    public double vertexY(int i) {
        return ys[i];
    }

    public double normalX(int i) {
        return nxs[i];
    }

    public double normalY(int i) {
        return nys[i];
    }

    @Override
    public Aabb bounds(Transform bodyTransform) {
        double c = bodyTransform.rotation().cos();
        double s = bodyTransform.rotation().sin();
        double px = bodyTransform.position().x();
        double py = bodyTransform.position().y();
        double minX = Double.POSITIVE_INFINITY;
        double minY = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY;
        double maxY = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < xs.length; i++) {
            double wx = c * xs[i] - s * ys[i] + px;
            double wy = s * xs[i] + c * ys[i] + py;
            minX = Math.min(minX, wx);
            minY = Math.min(minY, wy);
            maxX = Math.max(maxX, wx);
            maxY = Math.max(maxY, wy);
        }
        return new Aabb(minX, minY, maxX, maxY);
    }

    /** m = ρA; I_origin = ρ·J_centroid + m·|c|² (parallel axis theorem). */
    @Override
    public MassProperties massProperties(double density) {
        double rho = ShapeChecks.density(density);
        double mass = rho * area;
        return new MassProperties(mass, centroid, rho * unitInertiaAboutCentroid + mass * centroid.lengthSquared());
    }

    @Override
    public String kind() {
        return "polygon";
    }

    /** Equal when the stored (anticlockwise) vertex lists are bit-identical. */
    @Override
    public boolean equals(Object o) {
        return o instanceof PolygonShape p && Arrays.equals(xs, p.xs) && Arrays.equals(ys, p.ys);
    }

    @Override
    public int hashCode() {
        return 31 * Arrays.hashCode(xs) + Arrays.hashCode(ys);
    }

    @Override
    public String toString() {
        return "PolygonShape" + vertices;
    }
}
