package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.geometry.EdgeShape;
import crappy.geometry.PolygonShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import org.junit.jupiter.api.Test;

/**
 * A unit box on a static 30° slope with {@link ImpulseTiming#THIS_ITERATION} at coarse settings;
 * both surfaces get the same μ, so the combined friction is μ.
 *
 * <p>Sliding (μ = 0.2 < tan 30° = 0.577): every iteration gravity adds g·sinθ·H along the slope
 * and the friction impulse at its bound takes μ times the normal impulse, g·cosθ·H, back out, so
 * the velocity along the slope gains g(sinθ − μcosθ) per second. It is read 1 s apart after
 * 0.5 s. Tolerance 1e-8 relative: in each pass the friction bound uses the normal impulse before
 * that pass's normal update, a lag that the warm-started passes shrink to about 1e-9; a timing
 * defect (a friction impulse dropped or counted twice) would be off by order 1.
 *
 * <p>Travel over that second: the friction impulse moves the box by its f·H share within the
 * iteration, so with RK4 (exact for constant acceleration) the box travels v₀·T + ½aT² to
 * rounding (1e-9 relative allowed). With NEXT_ITERATION it would run ahead by μ·g·cosθ·f·H·T, the
 * friction it does not move by (14 mm at deltaT 1/60, 1 iteration). Semi-implicit Euler adds ½·a·H·T
 * (positions run with the end-of-step velocity); its travel is printed, not asserted: the box
 * then rides tilted by about 6e-4 rad with one corner carrying the load, and runs 3.5 mm per
 * second ahead at deltaT 1/60, 1 iteration (docs/collision.md).
 *
 * <p>Sticking (μ = 0.8 > tan θ): the box must not creep. 1 mm in 10 s, as at the default
 * settings (InclineTest): the static friction anchors put back the slip that gravity makes inside
 * each iteration, so what is left is position correction's residue.
 */
class ThisIterationInclineTest {
    private static final double THETA = DMath.PI / 6;
    private static final Vec2 DOWN_SLOPE = new Vec2(DMath.cos(THETA), -DMath.sin(THETA));
    private static final Vec2 NORMAL = new Vec2(DMath.sin(THETA), DMath.cos(THETA));

    private static Body boxOnSlope(World world, double mu) {
        EdgeShape edge = new EdgeShape(DOWN_SLOPE.times(-40), DOWN_SLOPE.times(40), 0.5);
        world.addBody(BodyDef.staticBody(edge).withMaterial(0.0, mu));
        Vec2 p = NORMAL.times(0.5);
        return world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(p.x(), p.y())
                .withAngle(-THETA).withMaterial(0.0, mu));
    }

    private static void run(World world, double seconds) {
        long updates = Math.round(seconds / world.config().deltaT());
        for (long i = 0; i < updates; i++) {
            world.update();
        }
    }

    @Test
    void boxSlidesWithCoulombAccelerationAtCoarseSettings() {
        double mu = 0.2;
        double expected = CoarseSettings.G * (DMath.sin(THETA) - mu * DMath.cos(THETA));
        for (WorldConfig config : CoarseSettings.grid(ImpulseTiming.THIS_ITERATION, 1, 2)) {
            World world = new World(config);
            Body box = boxOnSlope(world, mu);
            run(world, 0.5);
            double v0 = box.velocity().dot(DOWN_SLOPE);
            Vec2 p0 = box.position();
            run(world, 1.0);
            double a = box.velocity().dot(DOWN_SLOPE) - v0;
            double travelled = box.position().minus(p0).dot(DOWN_SLOPE);
            double lag = config.integrator() == Integrator.SEMI_IMPLICIT_EULER ? 0.5 * expected * config.substepDeltaT() : 0;
            double expectedTravel = v0 + 0.5 * expected + lag;
            System.out.printf("slide %s: a %.12f expected %.12f relative %+.1e; travel %.9f expected %.9f relative %+.1e%n",
                    CoarseSettings.label(config), a, expected, a / expected - 1, travelled, expectedTravel,
                    travelled / expectedTravel - 1);
            assertEquals(expected, a, 1e-8 * expected, CoarseSettings.label(config));
            if (config.integrator() == Integrator.RK4) {
                assertEquals(expectedTravel, travelled, 1e-9 * expectedTravel, CoarseSettings.label(config));
            }
        }
    }

    @Test
    void boxSticksWhenFrictionExceedsTheSlopeAtCoarseSettings() {
        for (WorldConfig config : CoarseSettings.grid(ImpulseTiming.THIS_ITERATION, 1, 2)) {
            World world = new World(config);
            Body box = boxOnSlope(world, 0.8);
            run(world, 0.2);
            Vec2 start = box.position();
            run(world, 10.0);
            double drift = box.position().minus(start).length();
            System.out.printf("stick %s: drift %.3e in 10 s%n", CoarseSettings.label(config), drift);
            assertTrue(drift < 1e-3, CoarseSettings.label(config) + ": box drifted " + drift);
        }
    }
}
