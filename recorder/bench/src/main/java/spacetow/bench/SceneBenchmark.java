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
 * scenes is not enough for the compiler to settle), then {@link #TIMED_RUNS} timed runs of a
 * freshly built world without the probe.
 * The cost is the median timed run divided by the updates per run, in CPU time of the simulating
 * thread: on a machine shared with other work, wall time would also count the time the thread
 * waits for a core. Every run must end on the same
 * state hash as the first; a mismatch is a determinism failure, reported as an error.
 * The bytes allocated per update are the simulating thread's allocation counter over the update
 * loops of all timed runs (building the worlds excluded), divided by the updates they ran.
 */
public final class SceneBenchmark {
    public static final double DELTA_T = 1.0 / 60.0;
    public static final Vec2 GRAVITY = new Vec2(0.0, -10.0);
    public static final int TIMED_RUNS = 5;
    public static final int EXTRA_WARMUP_RUNS = 2;
    private static final com.sun.management.ThreadMXBean THREADS =
            (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
    private static final List<BenchScene> SCENES = List.of(new RainScene(), new PyramidScene(), new CaveScene());

    /** One scene's figures. */
    public record Result(String scene, Preset preset, int updates, double microsPerUpdate, long hash,
            String qualityName, double quality, long bytesPerUpdate) {
        /**
         * The documented line: {@code scene=<name> us_per_update=<median> hash=<hex> <quality>=<value>
         * bytes_per_update=<mean>}.
         */
        public String line() {
            return String.format(Locale.ROOT, "scene=%s us_per_update=%.1f hash=%s %s=%.6f bytes_per_update=%d", scene,
                    microsPerUpdate, StateHash.hex(hash), qualityName, quality, bytesPerUpdate);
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

    /** Runs the scene called {@code name} without sleeping; an unknown name is rejected naming the known ones. */
    public static Result run(String name, Preset preset) {
        return run(name, preset, SleepSettings.OFF);
    }

    /** Runs the scene called {@code name} with {@code sleep}. */
    public static Result run(String name, Preset preset, SleepSettings sleep) {
        BenchScene scene = scene(name);
        WorldConfig config = config(preset, sleep);
        World probed = scene.build(config);
        QualityProbe probe = scene.probe(probed);
        for (int i = 0; i < scene.updates(); i++) {
            probed.update();
            probe.observe();
        }
        long hash = probed.stateHash();
        for (int r = 0; r < EXTRA_WARMUP_RUNS; r++) {
            runOnce(scene, config, hash, name, "warm-up run " + (r + 1));
        }
        long[] nanos = new long[TIMED_RUNS];
        long bytes = 0;
        for (int r = 0; r < TIMED_RUNS; r++) {
            RunCost cost = runOnce(scene, config, hash, name, "timed run " + (r + 1));
            nanos[r] = cost.nanos();
            bytes += cost.bytes();
        }
        Arrays.sort(nanos);
        double micros = nanos[TIMED_RUNS / 2] / 1e3 / scene.updates();
        long bytesPerUpdate = Math.round((double) bytes / ((long) TIMED_RUNS * scene.updates()));
        return new Result(scene.name(), preset, scene.updates(), micros, hash, scene.qualityName(), probe.value(),
                bytesPerUpdate);
    }

    /** What one run's updates cost the simulating thread: CPU nanoseconds and bytes allocated. */
    private record RunCost(long nanos, long bytes) {
    }

    /** The cost of one run of a freshly built world; it must end on {@code hash}. */
    private static RunCost runOnce(BenchScene scene, WorldConfig config, long hash, String name, String what) {
        World world = scene.build(config);
        long thread = Thread.currentThread().getId();
        long allocated = THREADS.getThreadAllocatedBytes(thread);
        long start = THREADS.getCurrentThreadCpuTime(); // determinism-exempt: benchmark timing around whole runs
        for (int i = 0; i < scene.updates(); i++) {
            world.update();
        }
        long nanos = THREADS.getCurrentThreadCpuTime() - start; // determinism-exempt: benchmark timing
        long bytes = THREADS.getThreadAllocatedBytes(thread) - allocated;
        if (world.stateHash() != hash) {
            throw new IllegalStateException("scene " + name + " is not deterministic: " + what + " ended on hash "
                    + StateHash.hex(world.stateHash()) + ", the first run on " + StateHash.hex(hash));
        }
        return new RunCost(nanos, bytes);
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
