package crappy.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.math.DMath;
import crappy.math.Transform;
import crappy.math.Vec2;
import java.util.List;
import org.junit.jupiter.api.Test;

/** Area, centroid and inertia against closed-form values. */
class ShapeMassTest {
    /** Each figure is a handful of roundings of O(1) values: 1e-12 relative leaves ample room. */
    private static final double REL = 1e-12;

    private static void assertClose(double expected, double actual) {
        assertEquals(expected, actual, REL * Math.max(1.0, Math.abs(expected)));
    }

    @Test
    void boxAtOriginHasPlateInertia() {
        MassProperties mp = PolygonShape.box(1.0, 0.5).massProperties(2.0);
        // 2 x 1 box, density 2: m = 4, I = m (w² + h²) / 12 = 4 * 5 / 12
        assertClose(4.0, mp.mass());
        assertClose(0.0, mp.centroid().x());
        assertClose(0.0, mp.centroid().y());
        assertClose(5.0 / 3.0, mp.inertiaAboutOrigin());
        assertClose(5.0 / 3.0, mp.inertiaAboutCentroid());
    }

    @Test
    void offCentreRotatedBoxUsesParallelAxisTheorem() {
        PolygonShape box = PolygonShape.box(1.0, 0.5, new Vec2(3, 4), 0.7);
        MassProperties mp = box.massProperties(2.0);
        assertClose(4.0, mp.mass());
        assertClose(3.0, mp.centroid().x());
        assertClose(4.0, mp.centroid().y());
        assertClose(5.0 / 3.0 + 4.0 * 25.0, mp.inertiaAboutOrigin());
        assertClose(5.0 / 3.0, mp.inertiaAboutCentroid());
        assertClose(0.5, box.incircleRadius());
    }

    @Test
    void rightTriangleMatchesClosedForm() {
        PolygonShape tri = PolygonShape.of(List.of(new Vec2(0, 0), new Vec2(3, 0), new Vec2(0, 4)));
        MassProperties mp = tri.massProperties(1.5);
        double m = 1.5 * 6.0;
        assertClose(6.0, tri.area());
        assertClose(m, mp.mass());
        assertClose(1.0, mp.centroid().x());
        assertClose(4.0 / 3.0, mp.centroid().y());
        // right triangle with legs a, b: I_centroid = m (a² + b²) / 18
        double ic = m * (9.0 + 16.0) / 18.0;
        assertClose(ic, mp.inertiaAboutCentroid());
        assertClose(ic + m * (1.0 + 16.0 / 9.0), mp.inertiaAboutOrigin());
        // incircle about the centroid: distance to the nearest side; the legs are at x = 0 (1.0) and
        // y = 0 (4/3), the hypotenuse 4x + 3y = 12 at |4 + 4 - 12| / 5 = 0.8
        assertClose(0.8, tri.incircleRadius());
    }

    @Test
    void clockwiseInputIsStoredAnticlockwiseWithTheSameMass() {
        PolygonShape cw = PolygonShape.of(List.of(new Vec2(0, 4), new Vec2(3, 0), new Vec2(0, 0)));
        assertClose(6.0, cw.area());
        assertEquals(new Vec2(0, 4), cw.vertices().get(0));
        assertEquals(new Vec2(0, 0), cw.vertices().get(1));
        // first face (0,4)->(0,0) is the left leg: outward normal -x
        assertClose(-1.0, cw.normals().get(0).x());
        assertClose(0.0, cw.normals().get(0).y());
    }

    @Test
    void regularHexagonFarFromOriginKeepsPrecision() {
        double r = 2.0;
        Vec2 c = new Vec2(1e4, -2e4);
        List<Vec2> vs = new java.util.ArrayList<>();
        for (int i = 0; i < 6; i++) {
            vs.add(c.plus(Vec2.fromAngle(i * DMath.PI / 3).times(r)));
        }
        PolygonShape hex = PolygonShape.of(vs);
        MassProperties mp = hex.massProperties(1.0);
        double area = 1.5 * DMath.sqrt(3.0) * r * r;
        // regular hexagon of circumradius r: I_centroid = 5 m r² / 12
        assertEquals(area, mp.mass(), 1e-9 * area);
        assertEquals(5.0 * area * r * r / 12.0, mp.inertiaAboutCentroid(), 1e-6 * area);
        assertEquals(c.x(), mp.centroid().x(), 1e-9);
        assertEquals(c.y(), mp.centroid().y(), 1e-9);
    }

    @Test
    void circleAtOriginAndOffCentre() {
        MassProperties mp = CircleShape.of(0.5).massProperties(4.0);
        double m = 4.0 * DMath.PI * 0.25;
        assertClose(m, mp.mass());
        assertClose(0.5 * m * 0.25, mp.inertiaAboutOrigin());
        MassProperties off = new CircleShape(new Vec2(-1, 2), 0.5).massProperties(4.0);
        assertClose(0.5 * m * 0.25 + m * 5.0, off.inertiaAboutOrigin());
        assertClose(0.5 * m * 0.25, off.inertiaAboutCentroid());
    }

    @Test
    void edgesAndLinesAreMassless() {
        EdgeShape edge = new EdgeShape(new Vec2(0, 0), new Vec2(2, 0), 1.0);
        assertEquals(0.0, edge.massProperties(5.0).mass());
        assertEquals(0.0, edge.massProperties(5.0).inertiaAboutOrigin());
        assertEquals(new Vec2(1, 0), edge.massProperties(5.0).centroid());
        assertEquals(0.0, new LineShape(new Vec2(0, 0), new Vec2(0, 3)).massProperties(1.0).mass());
    }

    @Test
    void edgeNormalFacesLeftOfItsDirection() {
        Vec2 n = new EdgeShape(new Vec2(-1, 0), new Vec2(1, 0), 0.0).normal();
        assertEquals(0.0, n.x(), 0.0);
        assertEquals(1.0, n.y(), 0.0);
    }

    @Test
    void worldBoundsFollowTheBodyTransform() {
        Transform t = Transform.of(10, 20, DMath.PI / 2);
        Aabb circle = new CircleShape(new Vec2(1, 0), 0.5).bounds(t);
        // centre (1, 0) turned a quarter anticlockwise is (0, 1), then moved to (10, 21)
        assertClose(9.5, circle.minX());
        assertClose(20.5, circle.minY());
        assertClose(10.5, circle.maxX());
        assertClose(21.5, circle.maxY());

        Aabb box = PolygonShape.box(2, 1).bounds(t);
        assertClose(9.0, box.minX());
        assertClose(11.0, box.maxX());
        assertClose(18.0, box.minY());
        assertClose(22.0, box.maxY());

        // a floor edge of depth 0.5 faces up: its bounds reach 0.5 below the face
        Aabb edge = new EdgeShape(new Vec2(0, 0), new Vec2(4, 0), 0.5).bounds(Transform.IDENTITY);
        assertClose(-0.5, edge.minY());
        assertClose(0.0, edge.maxY());
        assertClose(0.0, edge.minX());
        assertClose(4.0, edge.maxX());

        Aabb line = new LineShape(new Vec2(3, 1), new Vec2(-1, 2)).bounds(Transform.of(1, 1, 0));
        assertClose(0.0, line.minX());
        assertClose(2.0, line.minY());
        assertClose(4.0, line.maxX());
        assertClose(3.0, line.maxY());
    }
}
