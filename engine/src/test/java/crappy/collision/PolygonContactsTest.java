package crappy.collision;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.geometry.PolygonShape;
import crappy.math.Transform;
import crappy.math.Vec2;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.function.Supplier;
import org.junit.jupiter.api.Test;

/**
 * The polygon–polygon manifold against a plain search for the reference face: every face of both
 * polygons measured over every vertex of the other, the greatest separation kept (the first face
 * of equals), then the same clipping. The manifolds must agree bit for bit, since the search that
 * skips faces early is only a faster way to the same face and the same separations.
 */
class PolygonContactsTest {
    private final PolygonContacts polygons = new PolygonContacts();
    private final Manifold fast = new Manifold();
    private final Manifold plain = new Manifold();
    private int contacts;

    @Test
    void randomConvexPairsGiveThePlainSearchManifoldBitForBit() {
        Random random = new Random(23);
        List<PolygonShape> shapes = new ArrayList<>();
        shapes.add(PolygonShape.box(0.5, 0.5));
        shapes.add(PolygonShape.box(1.0, 0.25));
        for (int k = 0; k < 30; k++) {
            shapes.add(randomConvex(random, 3 + random.nextInt(6)));
        }
        for (int k = 0; k < 100_000; k++) {
            PolygonShape a = shapes.get(random.nextInt(shapes.size()));
            PolygonShape b = shapes.get(random.nextInt(shapes.size()));
            Transform ta = Transform.of(2 * random.nextDouble(), 2 * random.nextDouble(), 7 * random.nextDouble());
            Transform tb = Transform.of(2 * random.nextDouble(), 2 * random.nextDouble(), 7 * random.nextDouble());
            check(a, ta, b, tb, 0.2 * random.nextDouble());
        }
        assertTrue(contacts > 25_000, "random poses should touch often, got " + contacts);
    }

    /**
     * Boxes on a grid of exact positions and right angles, as in a stack or a pyramid: separations
     * that tie exactly between faces, where the first face in index order must win as before.
     */
    @Test
    void boxesInExactTiesGiveThePlainSearchManifoldBitForBit() {
        PolygonShape[] boxes = {PolygonShape.box(0.5, 0.5), PolygonShape.box(1.0, 0.5), PolygonShape.box(0.25, 0.25)};
        double[] angles = {0.0, 0.5 * Math.PI, Math.PI, 1.5 * Math.PI};
        for (PolygonShape a : boxes) {
            for (PolygonShape b : boxes) {
                for (double angle : angles) {
                    for (int ix = -8; ix <= 8; ix++) {
                        for (int iy = -8; iy <= 8; iy++) {
                            check(a, Transform.of(0.0, 0.0, 0.0), b, Transform.of(0.25 * ix, 0.25 * iy, angle), 0.01);
                            check(a, Transform.of(0.0, 0.0, angle), b, Transform.of(0.25 * ix, 0.25 * iy, 0.0), 0.0);
                        }
                    }
                }
            }
        }
        assertTrue(contacts > 1000, "grid poses should touch often, got " + contacts);
    }

    private void check(PolygonShape a, Transform ta, PolygonShape b, Transform tb, double margin) {
        WorldPolygon pa = new Pose().set(ta).polygon(a);
        WorldPolygon pb = new Pose().set(tb).polygon(b);
        polygons.polygonPolygon(pa, pb, margin, fast);
        plainManifold(pa, pb, margin, plain);
        Supplier<String> pair = () -> a + " at " + ta + " and " + b + " at " + tb + ", margin " + margin;
        assertEquals(plain.pointCount, fast.pointCount, pair);
        if (plain.pointCount > 0) {
            contacts++;
            assertEquals(Double.doubleToRawLongBits(plain.normalX), Double.doubleToRawLongBits(fast.normalX), pair);
            assertEquals(Double.doubleToRawLongBits(plain.normalY), Double.doubleToRawLongBits(fast.normalY), pair);
        }
        for (int i = 0; i < plain.pointCount; i++) {
            assertEquals(Double.doubleToRawLongBits(plain.pointX[i]), Double.doubleToRawLongBits(fast.pointX[i]), pair);
            assertEquals(Double.doubleToRawLongBits(plain.pointY[i]), Double.doubleToRawLongBits(fast.pointY[i]), pair);
            assertEquals(Double.doubleToRawLongBits(plain.separation[i]), Double.doubleToRawLongBits(fast.separation[i]),
                    pair);
            assertEquals(plain.featureId[i], fast.featureId[i], pair);
            assertEquals(plain.vertexPoint[i], fast.vertexPoint[i], pair);
        }
    }

    /** The manifold by the plain search: both polygons' faces measured in full, A's face preferred within the bias. */
    private void plainManifold(WorldPolygon a, WorldPolygon b, double margin, Manifold out) {
        out.clear();
        int faceA = plainBestFace(a, b);
        double sepA = separation(a, faceA, b);
        int faceB = plainBestFace(b, a);
        double sepB = separation(b, faceB, a);
        if (sepA > margin || sepB > margin) {
            return;
        }
        if (sepB > sepA + PolygonContacts.REFERENCE_BIAS) {
            polygons.clipAgainst(b, faceB, a, margin, faceB, out);
            out.flip();
        } else {
            polygons.clipAgainst(a, faceA, b, margin, faceA, out);
        }
    }

    private static int plainBestFace(WorldPolygon a, WorldPolygon b) {
        int face = 0;
        double best = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < a.count; i++) {
            double s = separation(a, i, b);
            if (s > best) {
                best = s;
                face = i;
            }
        }
        return face;
    }

    private static double separation(WorldPolygon a, int i, WorldPolygon b) {
        double min = Double.POSITIVE_INFINITY;
        for (int j = 0; j < b.count; j++) {
            min = Math.min(min, a.nx(i) * (b.x(j) - a.x(i)) + a.ny(i) * (b.y(j) - a.y(i)));
        }
        return min;
    }

    /** A convex polygon of {@code n} vertices at sorted random angles on a jittered circle. */
    private static PolygonShape randomConvex(Random random, int n) {
        double[] angles = new double[n];
        for (int i = 0; i < n; i++) {
            angles[i] = 2 * Math.PI * (i + 0.8 * random.nextDouble()) / n;
        }
        double radius = 0.2 + random.nextDouble();
        List<Vec2> vertices = new ArrayList<>();
        for (double t : angles) {
            vertices.add(new Vec2(radius * StrictMath.cos(t), radius * StrictMath.sin(t)));
        }
        return PolygonShape.of(vertices);
    }
}
