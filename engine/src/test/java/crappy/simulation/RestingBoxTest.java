package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.ImpulseTiming;
import crappy.geometry.PolygonShape;
import crappy.math.Transform;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Named;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * A unit box dropped onto a floor edge settles on its face, not on its centroid (as it would if
 * polygons were collided as circles), and then stays put.
 *
 * <p>At the default configuration for 100 000 updates (2000 simulated seconds, ten million contact
 * iterations; about 14 s of CPU): penetration under 0.5% of its size, speed under 1e-4, bottom
 * corners level within 1e-6. The same run with its figures and timing is also a command:
 * {@code java -cp engine/target/classes:engine/target/test-classes crappy.simulation.RestingBoxTest
 * 100000} (figures in docs/collision.md).
 *
 * <p>At the coarse settings ({@link CoarseSettings}: 1 and 2 iterations per update, deltaT 1/60 and
 * 0.02, RK4 and semi-implicit Euler with 1 and 4 sub-steps, 8/3 passes) for 10 000 updates with
 * {@link ImpulseTiming#THIS_ITERATION}: the support impulse Δv = g·H also moves the box by
 * Δv·f·H = f·g·H², exactly the drop the integrator made this iteration, so nothing is left for
 * position correction but what it tolerates anyway: the bound is the 0.5 mm slop
 * ({@code ContactSolver.LINEAR_SLOP}). The box is at rest, so any drift between the first and the
 * last update is a defect: 1e-9 m over 10 000 updates would be 1e-13 m per update, rounding level.
 * Its speed after each solve is the residue of cancelling g·H = 0.16 m/s: 1e-9 m/s is 1e-8 of it.
 * With {@link ImpulseTiming#NEXT_ITERATION} at the same settings the box sinks by f·g·H² (0.34 mm
 * to 3.9 mm here) every iteration and each position pass removes only a fifth of the depth beyond
 * the slop, so it ends every update deeper than the slop.
 */
public class RestingBoxTest {
    static final double SIZE = 1.0;
    private static final double SLOP = 0.0005;
    private static final int DEFAULT_UPDATES = 100_000;
    private static final int COARSE_UPDATES = 10_000;

    /** Worst penetration, speed, bottom-corner height difference and drift over the updates after settling. */
    record Figures(double penetration, double speed, double tilt, double drift) {
    }

    static Figures run(WorldConfig config, int updates) {
        World world = new World(config);
        ContactScenes.floor(world, 5, 0.5, 0.0);
        Body box = ContactScenes.dynamic(world, PolygonShape.box(SIZE / 2, SIZE / 2), 0.3, 0.6, 0.5, 0.0);
        for (int u = 0; u < 100; u++) {
            world.update(); // to fall 0.1 and settle
        }
        Vec2 start = box.position();
        double pen = 0;
        double speed = 0;
        double tilt = 0;
        double drift = 0;
        for (int u = 0; u < updates; u++) {
            world.update();
            Transform t = box.transform();
            Vec2 left = t.apply(new Vec2(-SIZE / 2, -SIZE / 2));
            Vec2 right = t.apply(new Vec2(SIZE / 2, -SIZE / 2));
            pen = Math.max(pen, -Math.min(left.y(), right.y()));
            speed = Math.max(speed, box.velocity().length() + Math.abs(box.angularVelocity()) * SIZE);
            tilt = Math.max(tilt, Math.abs(left.y() - right.y()));
            drift = Math.max(drift, box.position().minus(start).length());
        }
        return new Figures(pen, speed, tilt, drift);
    }

    /** The default configuration, then the coarse settings with same-iteration impulses and 1 or 4 sub-steps. */
    static List<Named<WorldConfig>> settings() {
        List<Named<WorldConfig>> out = new ArrayList<>();
        out.add(CoarseSettings.named(WorldConfig.DEFAULT));
        for (int substeps : new int[] {1, 4}) {
            for (WorldConfig base : CoarseSettings.grid(ImpulseTiming.THIS_ITERATION, 1, 2)) {
                out.add(CoarseSettings.named(base.withSubsteps(substeps)));
            }
        }
        return out;
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("settings")
    void boxRestsOnItsFaceNotItsCentroid(WorldConfig config) {
        String where = CoarseSettings.label(config);
        if (CoarseSettings.isDefault(config)) {
            Figures f = run(config, DEFAULT_UPDATES);
            assertTrue(f.penetration() < 0.005 * SIZE, where + ": penetration " + f.penetration());
            assertTrue(f.speed() < 1e-4, where + ": speed " + f.speed());
            assertTrue(f.tilt() < 1e-6, where + ": bottom corners differ in height by " + f.tilt());
            return;
        }
        Figures f = run(config, COARSE_UPDATES);
        Figures old = run(config.withContacts(CoarseSettings.contacts(ImpulseTiming.NEXT_ITERATION)), COARSE_UPDATES);
        System.out.printf("resting box %s: penetration %.3e drift %.1e speed %.1e | NEXT_ITERATION: "
                + "penetration %.3e drift %.1e speed %.1e%n", where, f.penetration(), f.drift(), f.speed(),
                old.penetration(), old.drift(), old.speed());
        assertTrue(f.penetration() <= SLOP, where + ": penetration " + f.penetration());
        assertTrue(f.drift() < 1e-9, where + ": drift " + f.drift());
        assertTrue(f.speed() < 1e-9, where + ": speed " + f.speed());
        assertTrue(old.penetration() > SLOP, where + ": NEXT_ITERATION penetration " + old.penetration());
    }

    /** The full-length figure at the default configuration: {@code java -cp ... crappy.simulation.RestingBoxTest [updates]}. */
    public static void main(String[] args) {
        int updates = args.length > 0 ? Integer.parseInt(args[0]) : DEFAULT_UPDATES;
        java.lang.management.ThreadMXBean cpu = java.lang.management.ManagementFactory.getThreadMXBean();
        long t0 = cpu.getCurrentThreadCpuTime();
        Figures f = run(WorldConfig.DEFAULT, updates);
        System.out.printf("%d updates: max penetration %.3e (%.3f%% of size), max speed %.3e, max tilt %.3e, %.1f CPU µs/update%n",
                updates, f.penetration(), 100 * f.penetration() / SIZE, f.speed(), f.tilt(),
                (cpu.getCurrentThreadCpuTime() - t0) / 1e3 / (updates + 100));
    }
}
