package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.WarmStartState;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * A body resting on two corners carries its weight on them as statics says: N₁ + N₂ = m·g and
 * N₁·(x₁ − x_c) + N₂·(x₂ − x_c) = 0, so N₁ = m·g·(x₂ − x_c)/(x₂ − x₁). Over an iteration of length
 * H the solver's accumulated normal impulses must be those forces times H. The body is a convex
 * trapezoid whose top is shifted to one side, so its centre of mass is off the middle of its base
 * and the two corners carry different loads; the two-point block solve (both normal impulses at
 * once) finds the split within each solve, where point-by-point passes leave a face contact
 * rocking between its corners.
 *
 * <p>Tolerance 1e-9 of the total: at rest the impulses are the exact solution of the 2×2 problem,
 * up to rounding in the effective masses (about 1e-15) and the residual motion of a body settled
 * within the slop. The ground and the body have restitution 0.5, so this also checks that a
 * resting contact at 60 Hz does not bounce: it meets its support at |g|·H = 0.16 m/s every
 * iteration, below the bounce threshold max(0.05, 2·|g|·H).
 */
class TwoPointSupportTest {
    private static final double G = 9.81;
    private static final List<Vec2> TRAPEZOID = List.of(new Vec2(-1.0, 0.0), new Vec2(1.0, 0.0), new Vec2(0.8, 1.0),
            new Vec2(0.0, 1.0));

    @Test
    void cornersCarryTheStaticLoadsAtCoarseSettings() {
        for (ImpulseTiming timing : ImpulseTiming.values()) {
            for (double deltaT : CoarseSettings.DELTA_TS) {
                WorldConfig config = CoarseSettings.config(Integrator.RK4, deltaT, 1, 4, timing);
                check(config);
            }
        }
    }

    @Test
    void cornersCarryTheStaticLoadsAtTheEngineDefaults() {
        check(WorldConfig.DEFAULT);
    }

    private static void check(WorldConfig config) {
        World world = new World(config);
        world.addBody(BodyDef.staticBody(PolygonShape.box(5.0, 0.5)).withPosition(0.0, -0.5));
        Body body = world.addBody(BodyDef.dynamic(PolygonShape.of(TRAPEZOID)).withMaterial(0.5, 0.5));
        for (int i = 0; i < 300; i++) {
            world.update();
        }
        double h = config.iterationDeltaT();
        double xc = body.centerOfMassX();
        // the base corners (local (-1, 0) and (1, 0)) in world x: lever arms of a body resting tilted
        double reach = StrictMath.cos(body.angle());
        double x1 = body.positionX() - reach;
        double x2 = body.positionX() + reach;
        double total = body.mass() * G * h;
        double[] expected = {total * (x2 - xc) / (x2 - x1), total * (xc - x1) / (x2 - x1)};
        double[] measured = normalImpulses(world.capture().contacts());
        Arrays.sort(expected);
        Arrays.sort(measured);
        System.out.printf("two-point support %s: impulses %.12e %.12e, statics %.12e %.12e, angle %.3e%n",
                CoarseSettings.label(config), measured[0], measured[1], expected[0], expected[1], body.angle());
        assertTrue(expected[1] > 1.3 * expected[0], "the load split is uneven: " + Arrays.toString(expected));
        for (int i = 0; i < 2; i++) {
            assertEquals(expected[i], measured[i], 1e-9 * total, CoarseSettings.label(config) + " corner " + i);
        }

    }

    private static double[] normalImpulses(WarmStartState cache) {
        List<WarmStartState.Point> points = cache.points();
        assertEquals(2, points.size(), "one contact of two points: " + points);
        return new double[] {points.get(0).normalImpulse(), points.get(1).normalImpulse()};
    }
}
