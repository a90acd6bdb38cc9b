package reference;

import crappy.dynamics.BodyDef;
import crappy.world.StateHash;
import spacetow.bench.QualityProbe;
import spacetow.bench.SceneBenchmark;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * {@code ReferenceBenchmark <jbox2d|dyn4j> <rain|pyramid|cave> <on|off>}: one standard scene of
 * {@code spacetow bench scene}, converted from the world CRAPPY's scene class builds, simulated in a
 * reference engine with its resting-body optimisation on or off, timed as {@link SceneBenchmark}
 * times CRAPPY.
 *
 * <p>Procedure (as SceneBenchmark's): one untimed run in which the scene's own quality probe
 * watches the mirrored poses after every step, then more untimed runs by the same rule as CRAPPY's
 * ({@link SceneBenchmark#warmsUpAgain}), a step counting as awake when it moves some body (these
 * engines' resting bodies do not move), so a scene that soon comes to rest gets the same warm-up
 * in both; then {@link SceneBenchmark#TIMED_RUNS} timed runs, each of a freshly converted world;
 * the cost is the median run's CPU time of this thread divided by the steps per run. Every run
 * must end on the same poses as the first (a fingerprint of every body's origin and angle).
 *
 * <p>Prints a check line (body counts and total dynamic mass, reference against CRAPPY), then
 * {@code engine=<e> scene=<s> rest=<on|off> us_per_update=<median> quality=<value>}.
 */
public final class ReferenceBenchmark {
    private static final ThreadMXBean THREADS = ManagementFactory.getThreadMXBean();

    private ReferenceBenchmark() {
    }

    public static void main(String[] args) {
        if (args.length != 3) {
            throw new IllegalArgumentException("arguments must be <jbox2d|dyn4j> <rain|pyramid|cave> <on|off> but were "
                    + String.join(" ", args));
        }
        String engine = args[0];
        SceneWorld scene = SceneWorld.of(args[1]);
        boolean rest = onOff(args[2]);
        ReferenceWorld probed = convert(engine, scene.defs(), rest);
        System.out.println(scene.check(engine, probed));
        QualityProbe probe = scene.scene().probe(scene.mirror());
        int updates = scene.scene().updates();
        int awakeSteps = 0;
        long before = fingerprint(probed);
        for (int i = 0; i < updates; i++) {
            probed.step();
            scene.mirror(probed);
            probe.observe();
            long after = fingerprint(probed);
            awakeSteps += after == before ? 0 : 1;
            before = after;
        }
        long poses = before;
        for (int runs = 1; SceneBenchmark.warmsUpAgain(runs, awakeSteps, updates); runs++) {
            awakeSteps += warmUpOnce(engine, scene, rest, poses);
        }
        long[] nanos = new long[SceneBenchmark.TIMED_RUNS];
        for (int r = 0; r < nanos.length; r++) {
            nanos[r] = runOnce(engine, scene, rest, poses);
        }
        Arrays.sort(nanos);
        double micros = nanos[nanos.length / 2] / 1e3 / updates;
        System.out.println(String.format(Locale.ROOT, "engine=%s scene=%s rest=%s us_per_update=%.1f quality=%.6f",
                engine, scene.scene().name(), args[2], micros, probe.value()));
    }

    private static boolean onOff(String value) {
        return switch (value) {
            case "on" -> true;
            case "off" -> false;
            default -> throw new IllegalArgumentException("rest must be on or off but was " + value);
        };
    }

    private static ReferenceWorld convert(String engine, List<BodyDef> defs, boolean rest) {
        return switch (engine) {
            case "jbox2d" -> new JBox2dWorld(defs, rest);
            case "dyn4j" -> new Dyn4jWorld(defs, rest);
            default -> throw new IllegalArgumentException("engine must be jbox2d or dyn4j but was " + engine);
        };
    }

    /** How many steps of one untimed run of a freshly converted world moved some body; it must end on {@code poses}. */
    private static int warmUpOnce(String engine, SceneWorld scene, boolean rest, long poses) {
        ReferenceWorld world = convert(engine, scene.defs(), rest);
        int moving = 0;
        long before = fingerprint(world);
        for (int i = 0; i < scene.scene().updates(); i++) {
            world.step();
            long after = fingerprint(world);
            moving += after == before ? 0 : 1;
            before = after;
        }
        requireRepeatable(engine, scene, world, poses);
        return moving;
    }

    /** CPU nanoseconds of one run of a freshly converted world; it must end on {@code poses}. */
    private static long runOnce(String engine, SceneWorld scene, boolean rest, long poses) {
        ReferenceWorld world = convert(engine, scene.defs(), rest);
        int updates = scene.scene().updates();
        long start = THREADS.getCurrentThreadCpuTime();
        for (int i = 0; i < updates; i++) {
            world.step();
        }
        long nanos = THREADS.getCurrentThreadCpuTime() - start;
        requireRepeatable(engine, scene, world, poses);
        return nanos;
    }

    private static void requireRepeatable(String engine, SceneWorld scene, ReferenceWorld world, long poses) {
        if (fingerprint(world) != poses) {
            throw new IllegalStateException(engine + " on scene " + scene.scene().name()
                    + " is not repeatable: a run ended on other poses than the first");
        }
    }

    private static long fingerprint(ReferenceWorld world) {
        long h = StateHash.OFFSET_BASIS;
        for (int i = 0; i < world.bodyCount(); i++) {
            h = StateHash.mix(h, world.originX(i));
            h = StateHash.mix(h, world.originY(i));
            h = StateHash.mix(h, world.angle(i));
        }
        return h;
    }
}
