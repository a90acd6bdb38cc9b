package spacetow.bench;

import crappy.dynamics.Body;
import crappy.dynamics.BodyType;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * What sleeping saves in a {@code bench scene --sleep} run: the first update after which every
 * dynamic and kinematic body is asleep, and what an update costs once they all are (the
 * "all-asleep update", which should do no per-body work), per update and per 1000 sleeping bodies.
 *
 * <p>Procedure: a fresh world is run through the scene's updates, then, when everything sleeps,
 * {@link #WARMUP_RUNS} untimed batches of {@link #UPDATES} updates let the compiler settle on the
 * all-asleep path (the code was compiled while bodies were awake; timed at once, the first batches
 * cost two to three times the settled figure), and then batches of {@link #UPDATES} updates are
 * timed in CPU time of the simulating thread, as {@link SceneBenchmark} times its runs, the median
 * of {@link #RUNS} such batches.
 *
 * @param asleepAt the first update after which every moving body is asleep, or -1 when that never happened
 * @param sleeping how many bodies sleep in the all-asleep updates (0 when they were not reached)
 * @param microsPerUpdate CPU µs of one all-asleep update, or NaN when they were not reached
 */
record AsleepCost(int asleepAt, int sleeping, double microsPerUpdate) {
    static final int UPDATES = 20000;
    static final int RUNS = 5;
    static final int WARMUP_RUNS = 10;

    /** {@code asleep_at=<update> all_asleep_us=<µs> all_asleep_us_per_1000=<µs per 1000 sleeping bodies>}. */
    String fields() {
        double per1000 = sleeping == 0 ? Double.NaN : microsPerUpdate * 1000.0 / sleeping;
        return String.format(Locale.ROOT, "asleep_at=%d all_asleep_us=%.3f all_asleep_us_per_1000=%.3f", asleepAt,
                microsPerUpdate, per1000);
    }

    /** True when no dynamic or kinematic body of {@code world} is awake. */
    static boolean allAsleep(World world) {
        List<Body> bodies = world.bodies();
        for (int i = 0, n = bodies.size(); i < n; i++) {
            Body b = bodies.get(i);
            if (b.type() != BodyType.STATIC && !b.isAsleep()) {
                return false;
            }
        }
        return true;
    }

    /** Runs {@code scene} to its end and then times all-asleep updates; {@code asleepAt} comes from the probed run. */
    static AsleepCost measure(BenchScene scene, WorldConfig config, int asleepAt) {
        World world = scene.build(config);
        for (int i = 0; i < scene.updates(); i++) {
            world.update();
        }
        if (!allAsleep(world)) {
            return new AsleepCost(asleepAt, 0, Double.NaN);
        }
        for (int i = 0; i < WARMUP_RUNS * UPDATES; i++) {
            world.update();
        }
        long[] nanos = new long[RUNS];
        for (int r = 0; r < RUNS; r++) {
            long start = SceneBenchmark.THREADS.getCurrentThreadCpuTime(); // determinism-exempt: benchmark timing
            for (int i = 0; i < UPDATES; i++) {
                world.update();
            }
            nanos[r] = SceneBenchmark.THREADS.getCurrentThreadCpuTime() - start; // determinism-exempt: benchmark timing
        }
        Arrays.sort(nanos);
        int sleeping = 0;
        for (Body b : world.bodies()) {
            sleeping += b.isAsleep() ? 1 : 0;
        }
        return new AsleepCost(asleepAt, sleeping, nanos[RUNS / 2] / 1e3 / UPDATES);
    }
}
