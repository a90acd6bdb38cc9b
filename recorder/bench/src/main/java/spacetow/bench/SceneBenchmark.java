package spacetow.bench;

import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.math.Vec2;
import crappy.world.Preset;
import crappy.world.StateHash;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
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
 */
public final class SceneBenchmark {
    public static final double DELTA_T = 1.0 / 60.0;
    public static final Vec2 GRAVITY = new Vec2(0.0, -10.0);
    public static final int TIMED_RUNS = 5;
    public static final int EXTRA_WARMUP_RUNS = 2;
    private static final ThreadMXBean THREADS = ManagementFactory.getThreadMXBean();
    private static final List<BenchScene> SCENES = List.of(new RainScene(), new PyramidScene(), new CaveScene());

    /** One scene's figures. */
    public record Result(String scene, Preset preset, int updates, double microsPerUpdate, long hash,
            String qualityName, double quality) {
        /** The documented line: {@code scene=<name> us_per_update=<median> hash=<hex> <quality>=<value>}. */
        public String line() {
            return String.format(Locale.ROOT, "scene=%s us_per_update=%.1f hash=%s %s=%.6f", scene, microsPerUpdate,
                    StateHash.hex(hash), qualityName, quality);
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
        for (int r = 0; r < TIMED_RUNS; r++) {
            nanos[r] = runOnce(scene, config, hash, name, "timed run " + (r + 1));
        }
        Arrays.sort(nanos);
        double micros = nanos[TIMED_RUNS / 2] / 1e3 / scene.updates();
        return new Result(scene.name(), preset, scene.updates(), micros, hash, scene.qualityName(), probe.value());
    }

    /** CPU nanoseconds of one run of a freshly built world; it must end on {@code hash}. */
    private static long runOnce(BenchScene scene, WorldConfig config, long hash, String name, String what) {
        World world = scene.build(config);
        long start = THREADS.getCurrentThreadCpuTime(); // determinism-exempt: benchmark timing around whole runs
        for (int i = 0; i < scene.updates(); i++) {
            world.update();
        }
        long nanos = THREADS.getCurrentThreadCpuTime() - start; // determinism-exempt: benchmark timing
        if (world.stateHash() != hash) {
            throw new IllegalStateException("scene " + name + " is not deterministic: " + what + " ended on hash "
                    + StateHash.hex(world.stateHash()) + ", the first run on " + StateHash.hex(hash));
        }
        return nanos;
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
