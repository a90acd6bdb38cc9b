package crappy.collision;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.DMath;
import crappy.math.Transform;
import crappy.math.Vec2;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

class NarrowPhaseTest {
    /** Exact geometry with O(1) coordinates: a few roundings. */
    private static final double EPS = 1e-12;

    private final NarrowPhase narrow = new NarrowPhase();
    private final Manifold m = new Manifold();

    private static final EdgeShape FLOOR = new EdgeShape(new Vec2(-5, 0), new Vec2(5, 0), 0.5);
    private static final LineShape LINE = new LineShape(new Vec2(-5, 0), new Vec2(5, 0));

    private void collide(Shape a, Transform ta, Shape b, Transform tb, double margin) {
        narrow.collide(a, ta, b, tb, margin, m);
    }

    @Test
    void overlappingCirclesTouchOnTheLineOfCentres() {
        collide(CircleShape.of(1), Transform.of(0, 0, 0), CircleShape.of(0.5), Transform.of(1.4, 0, 0), 0);
        assertEquals(1, m.pointCount());
        assertEquals(1.0, m.normalX(), EPS);
        assertEquals(0.0, m.normalY(), EPS);
        assertEquals(-0.1, m.separation(0), EPS);
        assertEquals(0.95, m.pointX(0), EPS);
    }

    @Test
    void circlesFromTheirWorldCentresGiveTheShapesManifoldBitForBit() {
        Random random = new Random(23);
        CirclePair fromCentres = new CirclePair();
        for (int trial = 0; trial < 2000; trial++) {
            CircleShape a = new CircleShape(new Vec2(random.nextDouble() - 0.5, random.nextDouble() - 0.5),
                    0.1 + random.nextDouble());
            CircleShape b = new CircleShape(new Vec2(random.nextDouble() - 0.5, random.nextDouble() - 0.5),
                    0.1 + random.nextDouble());
            Pose pa = new Pose().set(Transform.of(4 * random.nextDouble(), 4 * random.nextDouble(), 7 * random.nextDouble()));
            Pose pb = new Pose().set(Transform.of(4 * random.nextDouble(), 4 * random.nextDouble(), 7 * random.nextDouble()));
            double margin = 0.1 * random.nextDouble();
            narrow.collide(a, pa, b, pb, margin, m);
            boolean touching = fromCentres.collide(pa.worldX(a.center().x(), a.center().y()),
                    pa.worldY(a.center().x(), a.center().y()), a.radius(), pb.worldX(b.center().x(), b.center().y()),
                    pb.worldY(b.center().x(), b.center().y()), b.radius(), margin);
            assertEquals(m.pointCount(), touching ? 1 : 0, "trial " + trial);
            if (m.pointCount() > 0) {
                assertEquals(Double.doubleToRawLongBits(m.normalX()), Double.doubleToRawLongBits(fromCentres.normalX()));
                assertEquals(Double.doubleToRawLongBits(m.normalY()), Double.doubleToRawLongBits(fromCentres.normalY()));
                assertEquals(Double.doubleToRawLongBits(m.pointX(0)), Double.doubleToRawLongBits(fromCentres.pointX()));
                assertEquals(Double.doubleToRawLongBits(m.pointY(0)), Double.doubleToRawLongBits(fromCentres.pointY()));
                assertEquals(Double.doubleToRawLongBits(m.separation(0)),
                        Double.doubleToRawLongBits(fromCentres.separation()));
                assertEquals(0, m.featureId(0));
                assertEquals(false, m.isVertexPoint(0));
            }
        }
    }

    @Test
    void boxOnFloorEdgeRestsOnTwoPointsAtItsCorners() {
        collide(FLOOR, Transform.IDENTITY, PolygonShape.box(1, 0.5), Transform.of(2, 0.49, 0), 0);
        assertEquals(2, m.pointCount());
        assertEquals(0.0, m.normalX(), EPS);
        assertEquals(1.0, m.normalY(), EPS);
        double xs = m.pointX(0) + m.pointX(1);
        assertEquals(4.0, xs, EPS); // corners at x = 1 and x = 3
        assertEquals(1.0, Math.min(m.pointX(0), m.pointX(1)), EPS);
        for (int i = 0; i < 2; i++) {
            assertEquals(-0.01, m.separation(i), EPS);
        }
    }

    @Test
    void swappedOrderFlipsTheNormalAndKeepsThePoints() {
        collide(PolygonShape.box(1, 0.5), Transform.of(2, 0.49, 0), FLOOR, Transform.IDENTITY, 0);
        assertEquals(2, m.pointCount());
        assertEquals(-1.0, m.normalY(), EPS);
        assertEquals(-0.01, m.separation(0), EPS);
    }

    @Test
    void tiltedBoxTouchesWithItsLowestCorner() {
        double h = DMath.sqrt(2.0) / 2;
        collide(FLOOR, Transform.IDENTITY, PolygonShape.box(0.5, 0.5), Transform.of(0, h - 0.02, DMath.PI / 4), 0);
        assertEquals(1, m.pointCount());
        assertEquals(1.0, m.normalY(), EPS);
        assertEquals(-0.02, m.separation(0), 1e-12);
        assertEquals(0.0, m.pointX(0), 1e-12);
    }

    @Test
    void edgeIsOneWayButPushesOutWithinItsDepth() {
        CircleShape ball = CircleShape.of(0.2);
        // centre 0.3 behind the face, depth 0.5: pushed up and out
        collide(FLOOR, Transform.IDENTITY, ball, Transform.of(0, -0.3, 0), 0);
        assertEquals(1, m.pointCount());
        assertEquals(1.0, m.normalY(), EPS);
        assertEquals(-0.5, m.separation(0), EPS);
        // centre 0.6 behind: beyond the depth, the wall does not act
        collide(FLOOR, Transform.IDENTITY, ball, Transform.of(0, -0.6, 0), 0);
        assertEquals(0, m.pointCount());
        // a box whose centroid is beyond the depth is left alone too
        collide(FLOOR, Transform.IDENTITY, PolygonShape.box(0.4, 0.4), Transform.of(0, -0.6, 0), 0);
        assertEquals(0, m.pointCount());
        // a box just behind, within depth: pushed out along the normal
        collide(FLOOR, Transform.IDENTITY, PolygonShape.box(0.1, 0.1), Transform.of(0, -0.3, 0), 0);
        assertEquals(2, m.pointCount());
        assertEquals(1.0, m.normalY(), EPS);
        assertEquals(-0.4, m.separation(0), EPS);
    }

    @Test
    void lineCollidesFromBothSides() {
        CircleShape ball = CircleShape.of(0.2);
        collide(LINE, Transform.IDENTITY, ball, Transform.of(1, 0.15, 0), 0);
        assertEquals(1.0, m.normalY(), EPS);
        assertEquals(-0.05, m.separation(0), EPS);
        collide(LINE, Transform.IDENTITY, ball, Transform.of(1, -0.15, 0), 0);
        assertEquals(-1.0, m.normalY(), EPS);
        assertEquals(-0.05, m.separation(0), EPS);
        collide(LINE, Transform.IDENTITY, PolygonShape.box(1, 0.5), Transform.of(0, -0.45, 0), 0);
        assertEquals(2, m.pointCount());
        assertEquals(-1.0, m.normalY(), EPS);
        assertEquals(-0.05, m.separation(0), EPS);
    }

    @Test
    void edgeEndsAreRoundPoints() {
        CircleShape ball = CircleShape.of(0.5);
        // beyond the right end at 45° up: pushed radially away from (5, 0)
        double d = 0.4 / DMath.sqrt(2.0);
        collide(FLOOR, Transform.IDENTITY, ball, Transform.of(5 + d, d, 0), 0);
        assertEquals(1, m.pointCount());
        assertEquals(1 / DMath.sqrt(2.0), m.normalX(), EPS);
        assertEquals(1 / DMath.sqrt(2.0), m.normalY(), EPS);
        assertEquals(-0.1, m.separation(0), EPS);
        // a box beside the cliff, touching the end point with its left face: pushed sideways
        collide(FLOOR, Transform.IDENTITY, PolygonShape.box(0.5, 0.5), Transform.of(5.49, -0.2, 0), 0);
        assertEquals(1, m.pointCount());
        assertEquals(1.0, m.normalX(), EPS);
        assertEquals(0.0, m.normalY(), EPS);
        assertEquals(-0.01, m.separation(0), EPS);
    }

    @Test
    void boxOnBoxRestsOnTheFaceAndCornerHitsAFace() {
        PolygonShape box = PolygonShape.box(1, 1);
        collide(box, Transform.of(0, 0, 0), box, Transform.of(0.5, 1.98, 0), 0);
        assertEquals(2, m.pointCount());
        assertEquals(1.0, m.normalY(), EPS);
        assertEquals(-0.02, m.separation(0), EPS);
        assertEquals(-0.02, m.separation(1), EPS);
        double reach = DMath.sqrt(2.0);
        collide(box, Transform.of(0, 0, 0), box, Transform.of(0.3, 1 + reach - 0.03, DMath.PI / 4), 0);
        assertEquals(1, m.pointCount());
        assertEquals(1.0, m.normalY(), EPS);
        assertEquals(-0.03, m.separation(0), 1e-12);
    }

    @Test
    void speculativeMarginReportsApproachingShapesBeforeTheyTouch() {
        collide(FLOOR, Transform.IDENTITY, CircleShape.of(0.1), Transform.of(0, 0.15, 0), 0.1);
        assertEquals(1, m.pointCount());
        assertEquals(0.05, m.separation(0), EPS);
        collide(FLOOR, Transform.IDENTITY, CircleShape.of(0.1), Transform.of(0, 0.15, 0), 0.01);
        assertEquals(0, m.pointCount());
        collide(FLOOR, Transform.IDENTITY, PolygonShape.box(0.1, 0.1), Transform.of(0, 0.15, 0), 0.1);
        assertEquals(2, m.pointCount());
        assertEquals(0.05, m.separation(0), EPS);
    }

    @Test
    void segmentsMeetAtTheirEnds() {
        LineShape stick = new LineShape(new Vec2(0, 0), new Vec2(0, 1));
        collide(FLOOR, Transform.IDENTITY, stick, Transform.of(1, -0.1, 0), 0);
        assertEquals(1, m.pointCount());
        assertEquals(1.0, m.normalY(), EPS);
        assertEquals(-0.1, m.separation(0), EPS);
        collide(stick, Transform.of(1, -0.1, 0), FLOOR, Transform.IDENTITY, 0);
        assertEquals(-1.0, m.normalY(), EPS);
    }

    @Test
    void separatedShapesHaveNoContact() {
        Shape[] shapes = {CircleShape.of(0.5), PolygonShape.box(0.5, 0.5), FLOOR, LINE};
        for (Shape a : shapes) {
            for (Shape b : shapes) {
                collide(a, Transform.of(0, 0, 0.3), b, Transform.of(0, 20, 1.1), 0.1);
                assertEquals(0, m.pointCount(), a.kind() + " vs " + b.kind());
            }
        }
    }

    /**
     * Shapes of different kinds give the same contact in either order, normal reversed. (Two shapes
     * of one kind are not symmetric by design: near a tie the first shape's face is preferred.)
     */
    @Test
    void swappingShapesOnlyFlipsTheNormal() {
        Random rnd = new Random(99);
        Shape[] shapes = {CircleShape.of(0.5), new CircleShape(new Vec2(0.2, 0.1), 0.3), PolygonShape.box(0.5, 0.3),
            PolygonShape.of(List.of(new Vec2(0, 0), new Vec2(1, 0), new Vec2(0.2, 0.8))), FLOOR, LINE};
        Manifold back = new Manifold();
        int contacts = 0;
        for (int k = 0; k < 5000; k++) {
            Shape a = shapes[rnd.nextInt(shapes.length)];
            Shape b = shapes[rnd.nextInt(shapes.length)];
            if (a.kind().equals(b.kind())) {
                continue;
            }
            Transform ta = Transform.of(rnd.nextDouble(), rnd.nextDouble(), rnd.nextDouble() * 6);
            Transform tb = Transform.of(rnd.nextDouble() * 2, rnd.nextDouble() * 2, rnd.nextDouble() * 6);
            narrow.collide(a, ta, b, tb, 0.05, m);
            narrow.collide(b, tb, a, ta, 0.05, back);
            assertEquals(m.pointCount(), back.pointCount());
            for (int i = 0; i < m.pointCount(); i++) {
                assertEquals(m.normalX(), -back.normalX(), EPS);
                assertEquals(m.normalY(), -back.normalY(), EPS);
                assertEquals(m.separation(i), back.separation(i), EPS);
                contacts++;
            }
            for (int i = 0; i < m.pointCount(); i++) {
                assertTrue(m.separation(i) <= 0.05 + EPS);
            }
        }
        assertTrue(contacts > 500, "random poses should touch often, got " + contacts);
    }

    /**
     * A small box far beyond the end of a wall but within the speculative margin: face clipping
     * finds no overlap side-on, so the wall's end point gives the contact, as it does for a circle;
     * without it a box at 10⁴ units/s reached the wall from beyond its end and passed through.
     */
    @Test
    void polygonBeyondAWallEndMeetsTheEndPoint() {
        Vec2 c = new Vec2(16.58, 13.70);
        double d = c.minus(new Vec2(5, 0)).length();
        for (Shape wall : List.of(LINE, FLOOR)) {
            collide(PolygonShape.box(0.01, 0.005), Transform.of(c.x(), c.y(), 2.71), wall, Transform.IDENTITY, 20);
            assertEquals(1, m.pointCount(), wall.kind());
            assertTrue(m.separation(0) > d - 0.0112 && m.separation(0) < d - 0.005, wall.kind() + " " + m.separation(0));
            assertEquals((5 - c.x()) / d, m.normalX(), 1e-3, wall.kind());
            assertEquals(-c.y() / d, m.normalY(), 1e-3, wall.kind());
        }
    }

    @Test
    void polygonBehindAOneWayEdgeGetsNoEndPointContact() {
        collide(PolygonShape.box(0.01, 0.005), Transform.of(16.58, -13.70, 2.71), FLOOR, Transform.IDENTITY, 20);
        assertEquals(0, m.pointCount());
    }
}
