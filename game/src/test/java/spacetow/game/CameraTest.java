package spacetow.game;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.math.DMath;
import crappy.math.Vec2;
import org.junit.jupiter.api.Test;

class CameraTest {
    private static final Vec2 SPAWN = new Vec2(1.0, 2.0);

    @Test
    void movesAFixedFractionOfTheWayEachUpdate() {
        Camera camera = new Camera(Vec2.ZERO);
        camera.follow(CameraTarget.SHIP, new Vec2(10.0, -20.0), SPAWN);
        assertEquals(10.0 * Camera.SMOOTHING, camera.center().x(), 0.0);
        assertEquals(-20.0 * Camera.SMOOTHING, camera.center().y(), 0.0);
    }

    @Test
    void convergesGeometricallyOnAStillTarget() {
        Camera camera = new Camera(Vec2.ZERO);
        Vec2 target = new Vec2(4.0, 0.0);
        for (int i = 0; i < 100; i++) {
            camera.follow(CameraTarget.SHIP, target, SPAWN);
        }
        // Remaining distance is 4 (1 - s)^100; the tolerance covers 100 roundings of a value near 4.
        double expected = 4.0 - 4.0 * DMath.pow(1.0 - Camera.SMOOTHING, 100);
        assertEquals(expected, camera.center().x(), 100 * Math.ulp(4.0));
    }

    @Test
    void nonFiniteTargetIsReplacedByTheFallback() {
        for (Vec2 bad : new Vec2[] {new Vec2(Double.NaN, 0.0), new Vec2(0.0, Double.POSITIVE_INFINITY), null}) {
            Camera camera = new Camera(SPAWN);
            camera.follow(CameraTarget.CRASH_SITE, bad, SPAWN);
            assertTrue(camera.center().bitEquals(SPAWN), String.valueOf(bad));
            assertEquals(CameraTarget.CRASH_SITE, camera.target());
        }
    }

    @Test
    void overflowingStepSnapsToTheFallback() {
        Camera camera = new Camera(new Vec2(-Double.MAX_VALUE, 0.0));
        camera.follow(CameraTarget.SHIP, new Vec2(Double.MAX_VALUE, 0.0), SPAWN);
        assertTrue(camera.center().bitEquals(SPAWN), camera.center().toString());
    }

    @Test
    void nonFiniteFallbackAndStartBecomeTheOrigin() {
        Camera camera = new Camera(new Vec2(Double.NaN, Double.NaN));
        assertTrue(camera.center().bitEquals(Vec2.ZERO));
        camera.follow(CameraTarget.SHIP, new Vec2(Double.NaN, 1.0), new Vec2(Double.NaN, 1.0));
        assertTrue(camera.center().bitEquals(Vec2.ZERO));
    }

    @Test
    void sameInputsGiveBitIdenticalPaths() {
        Camera a = new Camera(Vec2.ZERO);
        Camera b = new Camera(Vec2.ZERO);
        for (int i = 0; i < 500; i++) {
            Vec2 target = new Vec2(DMath.sin(i * 0.1) * 7.0, i * 0.01);
            a.follow(CameraTarget.SHIP, target, SPAWN);
            b.follow(CameraTarget.SHIP, target, SPAWN);
        }
        assertTrue(a.center().bitEquals(b.center()));
    }
}
