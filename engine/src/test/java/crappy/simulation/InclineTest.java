package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import org.junit.jupiter.api.Test;

/**
 * Bodies on a static slope of angle θ. Both surfaces get the same μ, so the combined friction
 * √(μ·μ) is μ. Accelerations are measured from the velocity along the slope between t = 0.5 s and
 * t = 1.5 s, after any initial settling.
 */
class InclineTest {
    private static final double G = 9.81;
    private static final double THETA = DMath.PI / 6; // 30°: tan θ = 0.577

    private static final Vec2 DOWN_SLOPE = new Vec2(DMath.cos(THETA), -DMath.sin(THETA));
    private static final Vec2 NORMAL = new Vec2(DMath.sin(THETA), DMath.cos(THETA));

    private static World slope(double mu) {
        World world = new World();
        EdgeShape edge = new EdgeShape(DOWN_SLOPE.times(-20), DOWN_SLOPE.times(20), 0.5);
        world.addBody(BodyDef.staticBody(edge).withMaterial(0.0, mu));
        return world;
    }

    /** Puts {@code shape} on the slope at the origin, its lowest point {@code standoff} above the surface. */
    private static Body place(World world, Shape shape, double height, double mu) {
        Vec2 p = NORMAL.times(height);
        return world.addBody(BodyDef.dynamic(shape).withPosition(p.x(), p.y()).withAngle(-THETA).withMaterial(0.0, mu));
    }

    private static double alongSlope(Body b) {
        return b.velocity().dot(DOWN_SLOPE);
    }

    private static double measuredAcceleration(World world, Body body) {
        run(world, 25);
        double v0 = alongSlope(body);
        run(world, 50);
        double v1 = alongSlope(body);
        return (v1 - v0) / 1.0;
    }

    private static void run(World world, int updates) {
        for (int i = 0; i < updates; i++) {
            world.update();
        }
    }

    @Test
    void boxSticksWhenFrictionExceedsTheSlope() {
        World world = slope(0.8);
        Body box = place(world, PolygonShape.box(0.5, 0.5), 0.5, 0.8);
        run(world, 10);
        Vec2 start = box.position();
        run(world, 500);
        double drift = box.position().minus(start).length();
        System.out.println("stick drift " + drift);
        assertTrue(drift < 1e-3, "box drifted " + drift + " in 10 s on a slope it should stick to");
    }

    @Test
    void boxSlidesWithCoulombAcceleration() {
        double mu = 0.2;
        World world = slope(mu);
        Body box = place(world, PolygonShape.box(0.5, 0.5), 0.5, mu);
        double a = measuredAcceleration(world, box);
        double expected = G * (DMath.sin(THETA) - mu * DMath.cos(THETA));
        System.out.println("slide a=" + a + " expected " + expected + " rel " + (a / expected - 1));
        assertEquals(expected, a, 0.02 * expected);
    }

    @Test
    void discRollsWithTwoThirdsOfGSinTheta() {
        double mu = 1.0;
        World world = slope(mu);
        Body disc = place(world, CircleShape.of(0.3), 0.3, mu);
        double a = measuredAcceleration(world, disc);
        double expected = 2.0 / 3.0 * G * DMath.sin(THETA);
        System.out.println("roll a=" + a + " expected " + expected + " rel " + (a / expected - 1));
        assertEquals(expected, a, 0.03 * expected);
    }
}
