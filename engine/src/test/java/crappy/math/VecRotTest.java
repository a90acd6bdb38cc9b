package crappy.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class VecRotTest {
    private static final double EPS = 1e-15; // a few ulps of 1.0: results are single roundings of exact values

    @Test
    void rotationByQuarterTurnMapsXToY() {
        Vec2 r = Rot.of(DMath.PI / 2).apply(Vec2.UNIT_X);
        assertEquals(0.0, r.x(), EPS);
        assertEquals(1.0, r.y(), EPS);
    }

    @Test
    void inverseUndoesRotation() {
        Rot rot = Rot.of(0.7);
        Vec2 v = new Vec2(3, -2);
        Vec2 back = rot.applyInverse(rot.apply(v));
        assertEquals(v.x(), back.x(), 4 * EPS);
        assertEquals(v.y(), back.y(), 4 * EPS);
    }

    @Test
    void composedRotationAddsAngles() {
        assertEquals(0.3 + 0.5, Rot.of(0.3).then(Rot.of(0.5)).angle(), EPS);
    }

    @Test
    void crossOfAxesIsOne() {
        assertEquals(1.0, Vec2.UNIT_X.cross(Vec2.UNIT_Y));
        assertEquals(-1.0, Vec2.UNIT_Y.cross(Vec2.UNIT_X));
    }

    @Test
    void normalizingZeroThrowsInsteadOfNaN() {
        assertThrows(ArithmeticException.class, () -> Vec2.ZERO.normalized());
    }

    @Test
    void wrapAngleStaysInHalfOpenRange() {
        for (double a = -20; a < 20; a += 0.37) {
            double w = DMath.wrapAngle(a);
            assertTrue(w >= -DMath.PI && w < DMath.PI, "wrap(" + a + ") = " + w);
            assertEquals(DMath.sin(a), DMath.sin(w), 1e-12);
        }
    }

    @Test
    void transformRoundTrips() {
        Transform t = Transform.of(5, -1, 1.2);
        Vec2 p = new Vec2(0.25, 2);
        Vec2 back = t.applyInverse(t.apply(p));
        assertEquals(p.x(), back.x(), 1e-14);
        assertEquals(p.y(), back.y(), 1e-14);
    }
}
