package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.stream.Stream;
import org.junit.jupiter.api.Named;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Bodies on a static 30° slope. Both surfaces get the same μ, so the combined friction √(μ·μ) is
 * μ. Accelerations are measured from the velocity along the slope between t = 0.5 s and t = 1.5 s,
 * after any initial settling. The box cases run at the default configuration and at the coarse
 * settings with {@link ImpulseTiming#THIS_ITERATION} ({@link CoarseSettings}, 1 and 2 iterations).
 *
 * <p>Sliding (μ = 0.2 < tan 30° = 0.577): the velocity along the slope gains g(sinθ − μcosθ) per
 * second. At the default configuration within 2%. At the coarse settings every iteration gravity
 * adds g·sinθ·H along the slope and the friction impulse at its bound takes μ times the normal
 * impulse, g·cosθ·H, back out: tolerance 1e-8 relative, since in each pass the friction bound uses
 * the normal impulse before that pass's normal update, a lag that the warm-started passes shrink
 * to about 1e-9; a timing defect (a friction impulse dropped or counted twice) would be off by
 * order 1.
 *
 * <p>Travel over that second, at the coarse settings: the friction impulse moves the box by its
 * f·H share within the iteration, so with RK4 (exact for constant acceleration) the box travels
 * v₀·T + ½aT² to rounding (1e-9 relative allowed). With NEXT_ITERATION it would run ahead by
 * μ·g·cosθ·f·H·T, the friction it does not move by (14 mm at deltaT 1/60, 1 iteration).
 * Semi-implicit Euler adds ½·a·H·T (positions run with the end-of-step velocity); its travel is
 * printed, not asserted: the box then rides tilted by about 6e-4 rad with one corner carrying the
 * load, and runs 3.5 mm per second ahead at deltaT 1/60, 1 iteration (docs/collision.md).
 *
 * <p>Sticking (μ = 0.8 > tan θ): the box must not creep more than 1 mm in 10 s at any setting: the
 * static friction anchors put back the slip that gravity makes inside each iteration, so what is
 * left is position correction's residue.
 */
class InclineTest {
    private static final double G = 9.81;
    private static final double THETA = DMath.PI / 6; // 30°: tan θ = 0.577

    private static final Vec2 DOWN_SLOPE = new Vec2(DMath.cos(THETA), -DMath.sin(THETA));
    private static final Vec2 NORMAL = new Vec2(DMath.sin(THETA), DMath.cos(THETA));

    private static World slope(WorldConfig config, double mu) {
        World world = new World(config);
        EdgeShape edge = new EdgeShape(DOWN_SLOPE.times(-40), DOWN_SLOPE.times(40), 0.5);
        world.addBody(BodyDef.staticBody(edge).withMaterial(0.0, mu));
        return world;
    }

    /** Puts {@code shape} on the slope at the origin, its centre {@code height} above the surface. */
    private static Body place(World world, Shape shape, double height, double mu) {
        Vec2 p = NORMAL.times(height);
        return world.addBody(BodyDef.dynamic(shape).withPosition(p.x(), p.y()).withAngle(-THETA).withMaterial(0.0, mu));
    }

    private static double alongSlope(Body b) {
        return b.velocity().dot(DOWN_SLOPE);
    }

    private static void run(World world, double seconds) {
        long updates = Math.round(seconds / world.config().deltaT());
        for (long i = 0; i < updates; i++) {
            world.update();
        }
    }

    /** The default configuration, then the coarse settings with same-iteration impulses. */
    static Stream<Named<WorldConfig>> settings() {
        return Stream.concat(Stream.of(WorldConfig.DEFAULT),
                CoarseSettings.grid(ImpulseTiming.THIS_ITERATION, 1, 2).stream()).map(CoarseSettings::named);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("settings")
    void boxSticksWhenFrictionExceedsTheSlope(WorldConfig config) {
        World world = slope(config, 0.8);
        Body box = place(world, PolygonShape.box(0.5, 0.5), 0.5, 0.8);
        run(world, 0.2);
        Vec2 start = box.position();
        run(world, 10.0);
        double drift = box.position().minus(start).length();
        System.out.printf("stick %s: drift %.3e in 10 s%n", CoarseSettings.label(config), drift);
        assertTrue(drift < 1e-3, CoarseSettings.label(config) + ": box drifted " + drift
                + " in 10 s on a slope it should stick to");
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("settings")
    void boxSlidesWithCoulombAcceleration(WorldConfig config) {
        double mu = 0.2;
        double expected = G * (DMath.sin(THETA) - mu * DMath.cos(THETA));
        World world = slope(config, mu);
        Body box = place(world, PolygonShape.box(0.5, 0.5), 0.5, mu);
        run(world, 0.5);
        double v0 = alongSlope(box);
        Vec2 p0 = box.position();
        run(world, 1.0);
        double a = alongSlope(box) - v0;
        double travelled = box.position().minus(p0).dot(DOWN_SLOPE);
        double lag = config.integrator() == Integrator.SEMI_IMPLICIT_EULER ? 0.5 * expected * config.substepDeltaT() : 0;
        double expectedTravel = v0 + 0.5 * expected + lag;
        System.out.printf("slide %s: a %.12f expected %.12f relative %+.1e; travel %.9f expected %.9f relative %+.1e%n",
                CoarseSettings.label(config), a, expected, a / expected - 1, travelled, expectedTravel,
                travelled / expectedTravel - 1);
        if (CoarseSettings.isDefault(config)) {
            assertEquals(expected, a, 0.02 * expected);
            return;
        }
        assertEquals(expected, a, 1e-8 * expected, CoarseSettings.label(config));
        if (config.integrator() == Integrator.RK4) {
            assertEquals(expectedTravel, travelled, 1e-9 * expectedTravel, CoarseSettings.label(config));
        }
    }

    @Test
    void discRollsWithTwoThirdsOfGSinTheta() {
        double mu = 1.0;
        World world = slope(WorldConfig.DEFAULT, mu);
        Body disc = place(world, CircleShape.of(0.3), 0.3, mu);
        run(world, 0.5);
        double v0 = alongSlope(disc);
        run(world, 1.0);
        double a = alongSlope(disc) - v0;
        double expected = 2.0 / 3.0 * G * DMath.sin(THETA);
        System.out.println("roll a=" + a + " expected " + expected + " rel " + (a / expected - 1));
        assertEquals(expected, a, 0.03 * expected);
    }
}
