package spacetow.bench;

import crappy.dynamics.Body;
import crappy.dynamics.BodyType;
import crappy.dynamics.Connector;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.ArrayList;
import java.util.List;
import spacetow.level.SceneBuilder;
import spacetow.level.SceneDef;

/**
 * One run of a scene file at a configuration, recorded after every update: each dynamic body's
 * origin, the total energy and the kinetic energy (docs/scene-format.md, "accuracy", defines the
 * energy exactly). {@code spacetow tune} compares such tracks with a reference run's.
 */
final class SceneTrack {
    private static final ThreadMXBean THREADS = ManagementFactory.getThreadMXBean();

    /** Origins per update: x and y of every dynamic body, in file order. */
    final double[][] origins;
    final double[] energy;
    final double[] kinetic;
    /** Updates completed before the run ended (all of them unless it blew up). */
    final int updates;
    final boolean stable;
    /** CPU time of the simulating thread over the run, ns. */
    final long cpuNanos;

    private SceneTrack(double[][] origins, double[] energy, double[] kinetic, int updates, boolean stable,
            long cpuNanos) {
        this.origins = origins;
        this.energy = energy;
        this.kinetic = kinetic;
        this.updates = updates;
        this.stable = stable;
        this.cpuNanos = cpuNanos;
    }

    /** Runs {@code scene} at {@code config} for {@code updates} updates, or until its state blows up. */
    static SceneTrack run(SceneDef scene, WorldConfig config, int updates) {
        SceneBuilder.BuiltScene built = SceneBuilder.addTo(new World(config), scene);
        List<Body> dynamic = new ArrayList<>();
        for (Body b : built.bodies()) {
            if (b.type() == BodyType.DYNAMIC) {
                dynamic.add(b);
            }
        }
        double[][] origins = new double[updates][2 * dynamic.size()];
        double[] energy = new double[updates];
        double[] kinetic = new double[updates];
        World world = built.world();
        long cpu = 0;
        int done = 0;
        boolean stable = true;
        while (done < updates) {
            long start = THREADS.getCurrentThreadCpuTime(); // determinism-exempt: benchmark timing
            world.update();
            cpu += THREADS.getCurrentThreadCpuTime() - start; // determinism-exempt: benchmark timing
            if (!Trial.sane(world)) {
                stable = false;
                break;
            }
            record(world, dynamic, origins[done]);
            kinetic[done] = kineticEnergy(dynamic);
            energy[done] = kinetic[done] + potentialEnergy(world, dynamic);
            done++;
        }
        return new SceneTrack(origins, energy, kinetic, done, stable, cpu);
    }

    private static void record(World world, List<Body> dynamic, double[] into) {
        for (int i = 0; i < dynamic.size(); i++) {
            into[2 * i] = dynamic.get(i).positionX();
            into[2 * i + 1] = dynamic.get(i).positionY();
        }
    }

    /** Σ ½m|v|² + ½Iω² over the dynamic bodies (velocity of the centre of mass). */
    private static double kineticEnergy(List<Body> dynamic) {
        double sum = 0.0;
        for (Body b : dynamic) {
            double vx = b.velocityX();
            double vy = b.velocityY();
            double w = b.angularVelocity();
            sum += 0.5 * b.mass() * (vx * vx + vy * vy) + 0.5 * b.inertia() * w * w;
        }
        return sum;
    }

    /** Gravity's −m g·c over the dynamic bodies' centres of mass, plus ½k(length − natural length)² per connector. */
    private static double potentialEnergy(World world, List<Body> dynamic) {
        double gx = world.config().gravity().x();
        double gy = world.config().gravity().y();
        double sum = 0.0;
        for (Body b : dynamic) {
            sum -= b.mass() * (gx * b.centerOfMassX() + gy * b.centerOfMassY());
        }
        for (Connector c : world.connectors()) {
            double stretch = c.length() - c.naturalLength();
            sum += 0.5 * c.springConstant() * stretch * stretch;
        }
        return sum;
    }

    /** Largest distance between a dynamic body's origin here and in {@code reference}, over every update. */
    double positionError(SceneTrack reference) {
        double worst = 0.0;
        for (int u = 0; u < updates; u++) {
            double[] mine = origins[u];
            double[] theirs = reference.origins[u];
            for (int i = 0; i < mine.length; i += 2) {
                worst = Math.max(worst, Math.hypot(mine[i] - theirs[i], mine[i + 1] - theirs[i + 1]));
            }
        }
        return worst;
    }

    /**
     * Largest |E − E_ref| over every update, divided by the reference run's largest kinetic energy
     * (in joules, undivided, when the reference never moves).
     */
    double energyError(SceneTrack reference) {
        double scale = 0.0;
        for (int u = 0; u < reference.updates; u++) {
            scale = Math.max(scale, reference.kinetic[u]);
        }
        double worst = 0.0;
        for (int u = 0; u < updates; u++) {
            worst = Math.max(worst, Math.abs(energy[u] - reference.energy[u]));
        }
        return scale > 0.0 ? worst / scale : worst;
    }
}
