package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.ImpulseTiming;
import crappy.geometry.PolygonShape;
import crappy.math.Transform;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import org.junit.jupiter.api.Test;

/**
 * A unit box resting on a floor edge for 10 000 updates at coarse settings (1 and 2 iterations per
 * update, deltaT 1/60 and 0.02, RK4 and semi-implicit Euler with 1 and 4 sub-steps, 8/3 passes),
 * with both impulse timings.
 *
 * <p>With {@link ImpulseTiming#THIS_ITERATION} the support impulse Δv = g·H also moves the box by
 * Δv·f·H = f·g·H², exactly the drop the integrator made this iteration, so nothing is left for
 * position correction but what it tolerates anyway: the bound is the 0.5 mm slop
 * ({@code ContactSolver.LINEAR_SLOP}). The box is at rest, so any drift between the first and the
 * last update is a defect: 1e-9 m over 10 000 updates would be 1e-13 m per update, rounding level.
 * Its speed after each solve is the residue of cancelling g·H = 0.16 m/s: 1e-9 m/s is 1e-8 of it.
 * With {@link ImpulseTiming#NEXT_ITERATION} the box sinks by f·g·H² (0.34 mm to 3.9 mm here) every
 * iteration and each position pass removes only a fifth of the depth beyond the slop, so it ends
 * every update deeper than the slop.
 */
class ThisIterationRestingBoxTest {
    private static final double SIZE = 1.0;
    private static final double SLOP = 0.0005;
    private static final int UPDATES = 10_000;

    record Figures(double penetration, double drift, double speed) {
    }

    static Figures run(WorldConfig config) {
        World world = new World(config);
        ContactScenes.floor(world, 5, 0.5, 0.0);
        Body box = ContactScenes.dynamic(world, PolygonShape.box(SIZE / 2, SIZE / 2), 0.3, 0.5, 0.5, 0.0);
        for (int u = 0; u < 100; u++) {
            world.update();
        }
        Vec2 start = box.position();
        double pen = 0;
        double speed = 0;
        double drift = 0;
        for (int u = 0; u < UPDATES; u++) {
            world.update();
            Transform t = box.transform();
            Vec2 left = t.apply(new Vec2(-SIZE / 2, -SIZE / 2));
            Vec2 right = t.apply(new Vec2(SIZE / 2, -SIZE / 2));
            pen = Math.max(pen, -Math.min(left.y(), right.y()));
            speed = Math.max(speed, box.velocity().length() + Math.abs(box.angularVelocity()) * SIZE);
            drift = Math.max(drift, box.position().minus(start).length());
        }
        return new Figures(pen, drift, speed);
    }

    @Test
    void boxRestsWithinTheSlopWithoutDriftAtOneAndTwoIterations() {
        for (int substeps : new int[] {1, 4}) {
            for (WorldConfig base : CoarseSettings.grid(ImpulseTiming.THIS_ITERATION, 1, 2)) {
                WorldConfig config = base.withSubsteps(substeps);
                Figures f = run(config);
                Figures old = run(config.withContacts(CoarseSettings.contacts(ImpulseTiming.NEXT_ITERATION)));
                System.out.printf("resting box %s: penetration %.3e drift %.1e speed %.1e | NEXT_ITERATION: "
                        + "penetration %.3e drift %.1e speed %.1e%n", CoarseSettings.label(config), f.penetration(),
                        f.drift(), f.speed(), old.penetration(), old.drift(), old.speed());
                String where = CoarseSettings.label(config);
                assertTrue(f.penetration() <= SLOP, where + ": penetration " + f.penetration());
                assertTrue(f.drift() < 1e-9, where + ": drift " + f.drift());
                assertTrue(f.speed() < 1e-9, where + ": speed " + f.speed());
                assertTrue(old.penetration() > SLOP, where + ": NEXT_ITERATION penetration " + old.penetration());
            }
        }
    }
}
