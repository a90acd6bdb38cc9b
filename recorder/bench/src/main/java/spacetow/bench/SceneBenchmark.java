package spacetow.bench;

import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.math.Vec2;
import crappy.world.Preset;
import crappy.world.StateHash;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.lang.management.ManagementFactory;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * {@code spacetow bench scene}: the cost of one of the standard comparison scenes at deltaT 1/60 s
 * and gravity (0, -10), with a preset's solver knobs.
 *
 * <p>Procedure: one untimed run that watches the quality figure after every update, then
 * {@link #EXTRA_WARMUP_RUNS} more untimed runs (together the JIT warm-up: one run of the shorter
 * scenes is not enough for the compiler to settle), then further untimed runs until the untimed
 * runs together have made {@link #WARMUP_AWAKE_UPDATES} awake updates (no run starts once they
 * have made {@link #MAX_WARMUP_UPDATES} updates), then {@link #TIMED_RUNS} timed runs of a
 * freshly built world without the probe.
 * An awake update is one that begins with some dynamic or kinematic body awake, so it runs the
 * collision and solver stages; an update in which everything sleeps skips them. A scene that stays
 * awake makes its count in the first three runs; with sleeping on, the pyramid is awake for only
 * its first ~50 updates of 600, and three runs would give the compiler ~160 awake updates: the
 * timed runs then still ran partly compiled stages (≈ 430 µs per awake update against ≈ 330
 * settled). Counting awake updates gives a short awake phase the warm-up an awake scene gets;
 * counting updates, rather than running until run times settle, keeps the warm-up the same on a
 * quiet and on a loaded machine.
 * The cost is the median timed run divided by the updates per run, in CPU time of the simulating
 * thread: on a machine shared with other work, wall time would also count the time the thread
 * waits for a core. Every run must end on the same
 * state hash as the first; a mismatch is a determinism failure, reported as an error.
 * The bytes allocated per update are the simulating thread's allocation counter over the update
 * loops of all timed runs (building the worlds excluded), divided by the updates they ran; the
 * steady-state figure counts only the second half of each run, after a fresh world's buffers have
 * grown to the scene's size.
 */
public final class SceneBenchmark {
    public static final double DELTA_T = 1.0 / 60.0;
    public static final Vec2 GRAVITY = new Vec2(0.0, -10.0);
    public static final int TIMED_RUNS = 5;
    public static final int EXTRA_WARMUP_RUNS = 2;
    /**
     * Awake updates the untimed runs must make together before timing starts: what the three
     * untimed runs of a 600-update scene that never sleeps make.
     */
    public static final int WARMUP_AWAKE_UPDATES = 1800;
    /**
     * Untimed updates after which no further untimed run starts, whatever the awake count (a scene
     * that falls asleep almost at once): 100 runs of a 600-update scene, 10 of the cave.
     */
    public static final int MAX_WARMUP_UPDATES = 60_000;
    static final com.sun.management.ThreadMXBean THREADS =
            (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
    private static final List<BenchScene> SCENES = List.of(new RainScene(), new PyramidScene(), new CaveScene());

    /** One scene's figures. */
    public record Result(String scene, int updates, double microsPerUpdate, long hash,
            String qualityName, double quality, long bytesPerUpdate, long steadyBytesPerUpdate, AsleepCost asleep) {
        /**
         * The documented line: {@code scene=<name> us_per_update=<median> hash=<hex> <quality>=<value>
         * bytes_per_update=<mean> steady_bytes_per_update=<mean>}, and with sleeping on
         * {@link AsleepCost#fields()} after it.
         */
        public String line() {
            String line = String.format(Locale.ROOT,
                    "scene=%s us_per_update=%.1f hash=%s %s=%.6f bytes_per_update=%d steady_bytes_per_update=%d", scene,
                    microsPerUpdate, StateHash.hex(hash), qualityName, quality, bytesPerUpdate, steadyBytesPerUpdate);
            return asleep == null ? line : line + " " + asleep.fields();
        }
    }

    private SceneBenchmark() {
    }

    /** The scene names, in the order the command lists them. */
    public static List<String> names() {
        return SCENES.stream().map(BenchScene::name).toList();
    }

    /**
     * The configuration every scene runs at: deltaT 1/60 s, gravity (0, -10), the preset's knobs,
     * and {@code sleep} ({@link SleepSettings#OFF} unless asked for).
     */
    public static WorldConfig config(Preset preset, SleepSettings sleep) {
        return preset.applyTo(new WorldConfig(GRAVITY, DELTA_T, 1, 1, Integrator.SEMI_IMPLICIT_EULER)).withSleep(sleep);
    }

    /**
     * The same with the solver knobs of {@code setting}, spelt as the study labels its points
     * (integrator/iterations/substeps/velocity passes/position passes/timing, e.g.
     * {@code sie/1/1/4/1/this}); a malformed one is rejected naming what is wrong.
     */
    public static WorldConfig config(String setting, SleepSettings sleep) {
        return Setting.parse(setting).applyTo(new WorldConfig(GRAVITY, DELTA_T, 1, 1, Integrator.SEMI_IMPLICIT_EULER))
                .withSleep(sleep);
    }

    /** Runs the scene called {@code name} without sleeping; an unknown name is rejected naming the known ones. */
    public static Result run(String name, Preset preset) {
        return run(name, preset, SleepSettings.OFF);
    }

    /** Runs the scene called {@code name} with {@code sleep}. */
    public static Result run(String name, Preset preset, SleepSettings sleep) {
        return run(name, config(preset, sleep));
    }

    /** Runs the scene called {@code name} with {@code config} (deltaT and gravity as {@link #config} sets them). */
    public static Result run(String name, WorldConfig config) {
        BenchScene scene = scene(name);
        SleepSettings sleep = config.sleep();
        World probed = scene.build(config);
        QualityProbe probe = scene.probe(probed);
        int asleepAt = -1;
        int awakeUpdates = 0;
        for (int i = 0; i < scene.updates(); i++) {
            awakeUpdates += AsleepCost.allAsleep(probed) ? 0 : 1;
            probed.update();
            probe.observe();
            if (asleepAt < 0 && sleep.enabled() && AsleepCost.allAsleep(probed)) {
                asleepAt = i + 1;
            }
        }
        long hash = probed.stateHash();
        for (int runs = 1; warmsUpAgain(runs, awakeUpdates, scene.updates()); runs++) {
            awakeUpdates += warmUpOnce(scene, config, hash, name, "warm-up run " + runs);
        }
        long[] nanos = new long[TIMED_RUNS];
        long bytes = 0;
        long steadyBytes = 0;
        for (int r = 0; r < TIMED_RUNS; r++) {
            RunCost cost = runOnce(scene, config, hash, name, "timed run " + (r + 1));
            nanos[r] = cost.nanos();
            bytes += cost.bytes();
            steadyBytes += cost.secondHalfBytes();
        }
        Arrays.sort(nanos);
        double micros = nanos[TIMED_RUNS / 2] / 1e3 / scene.updates();
        long bytesPerUpdate = Math.round((double) bytes / ((long) TIMED_RUNS * scene.updates()));
        int secondHalf = scene.updates() - scene.updates() / 2;
        long steadyPerUpdate = Math.round((double) steadyBytes / ((long) TIMED_RUNS * secondHalf));
        AsleepCost asleep = sleep.enabled() ? AsleepCost.measure(scene, config, asleepAt) : null;
        return new Result(scene.name(), scene.updates(), micros, hash, scene.qualityName(), probe.value(),
                bytesPerUpdate, steadyPerUpdate, asleep);
    }

    /**
     * What one run's updates cost the simulating thread: CPU nanoseconds, bytes allocated, and the
     * bytes allocated over the second half of its updates.
     */
    private record RunCost(long nanos, long bytes, long secondHalfBytes) {
    }

    /**
     * Whether another untimed run is due after {@code runs} of them (the probed one included) that
     * made {@code awakeUpdates} awake updates together, for a scene of {@code updatesPerRun}; the
     * reference engines' benchmark warms up by the same rule.
     */
    public static boolean warmsUpAgain(int runs, int awakeUpdates, int updatesPerRun) {
        return runs <= EXTRA_WARMUP_RUNS
                || awakeUpdates < WARMUP_AWAKE_UPDATES && (long) runs * updatesPerRun < MAX_WARMUP_UPDATES;
    }

    /** One untimed run of a freshly built world, which must end on {@code hash}: how many of its updates were awake. */
    private static int warmUpOnce(BenchScene scene, WorldConfig config, long hash, String name, String what) {
        World world = scene.build(config);
        int awake = 0;
        for (int i = 0; i < scene.updates(); i++) {
            awake += AsleepCost.allAsleep(world) ? 0 : 1;
            world.update();
        }
        requireHash(world, hash, name, what);
        return awake;
    }

    /** The cost of one run of a freshly built world; it must end on {@code hash}. */
    private static RunCost runOnce(BenchScene scene, WorldConfig config, long hash, String name, String what) {
        World world = scene.build(config);
        long thread = Thread.currentThread().getId();
        long allocated = THREADS.getThreadAllocatedBytes(thread);
        long halfway = allocated;
        int half = scene.updates() / 2;
        long start = THREADS.getCurrentThreadCpuTime(); // determinism-exempt: benchmark timing around whole runs
        for (int i = 0; i < scene.updates(); i++) {
            if (i == half) {
                halfway = THREADS.getThreadAllocatedBytes(thread);
            }
            world.update();
        }
        long nanos = THREADS.getCurrentThreadCpuTime() - start; // determinism-exempt: benchmark timing
        long end = THREADS.getThreadAllocatedBytes(thread);
        long bytes = end - allocated;
        requireHash(world, hash, name, what);
        return new RunCost(nanos, bytes, end - halfway);
    }

    private static void requireHash(World world, long hash, String name, String what) {
        if (world.stateHash() != hash) {
            throw new IllegalStateException("scene " + name + " is not deterministic: " + what + " ended on hash "
                    + StateHash.hex(world.stateHash()) + ", the first run on " + StateHash.hex(hash));
        }
    }

    /** The scene called {@code name}; an unknown name is rejected naming the known ones. */
    public static BenchScene scene(String name) {
        for (BenchScene s : SCENES) {
            if (s.name().equals(name)) {
                return s;
            }
        }
        throw new IllegalArgumentException("scene must be one of " + String.join(", ", names()) + " but was " + name);
    }

    /** {@code SceneBenchmark <scene> [preset [sleep]]} (default fast, no sleeping, as the command): prints the scene's line. */
    public static void main(String[] args) {
        Preset preset = args.length > 1 ? Preset.named(args[1]) : Preset.FAST;
        SleepSettings sleep = args.length > 2 && args[2].equals("sleep") ? SleepSettings.ON : SleepSettings.OFF;
        System.out.println(run(args[0], preset, sleep).line());
    }
}
