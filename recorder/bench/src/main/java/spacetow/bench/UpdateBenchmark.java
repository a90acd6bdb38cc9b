package spacetow.bench;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.Integrator;
import crappy.dynamics.Truncation;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import crappy.world.StateHash;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.io.PrintWriter;
import java.lang.management.ManagementFactory;
import java.util.Locale;

/**
 * Cost of one update in steady state for a 100-body connector scene: bytes allocated on the
 * updating thread (target 0), wall-clock nanoseconds and the thread's CPU nanoseconds (less
 * disturbed by other load on the machine), per integrator, with collision handling on and off. The scene: 10 chains of 10 bodies (discs and boxes, off-centre anchors, so they turn)
 * hanging from static pivots on damped, partial-tanh-truncated connectors, at the default
 * configuration.
 *
 * <p>Run: {@code ./spacetow bench update [--warmup N] [--measured N]}, or {@code java -cp
 * recorder/cli/target/spacetow.jar spacetow.bench.UpdateBenchmark [warmupUpdates] [measuredUpdates]}.
 * It lives beside the other benchmarks, outside the engine, because it reads the clock.
 */
public final class UpdateBenchmark {
    public static final int CHAINS = 10;
    public static final int LINKS = 10;

    /** One measurement: averages over the measured updates, and the hash after the last one. */
    public record Result(Integrator integrator, boolean collisions, int bodies, double bytesPerUpdate,
            double nanosPerUpdate, double cpuNanosPerUpdate, long finalHash) {
    }

    private UpdateBenchmark() {
    }

    /** Builds the scene; with {@code collisions} false every body's can-collide mask is 0. */
    public static World scene(Integrator integrator, boolean collisions) {
        World world = new World(WorldConfig.DEFAULT.withIntegrator(integrator));
        int mask = collisions ? -1 : 0;
        for (int c = 0; c < CHAINS; c++) {
            double x0 = 3.0 * c;
            Body previous = world.addBody(BodyDef.staticBody(CircleShape.of(0.1)).withPosition(x0, 0)
                    .withTags(1, mask));
            for (int i = 0; i < LINKS; i++) {
                BodyDef def = i % 2 == 0 ? BodyDef.dynamic(CircleShape.of(0.25)) : BodyDef.dynamic(
                        PolygonShape.box(0.3, 0.15));
                Body link = world.addBody(def.withPosition(x0 + 0.9 * (i + 1), -0.2 * (i + 1)).withTags(1, mask));
                Vec2 anchor = i == 0 ? Vec2.ZERO : new Vec2(0.2, 0.05);
                world.addConnector(new ConnectorDef(previous, anchor, link, new Vec2(-0.2, 0.0),
                        ConnectorDef.IMPLICIT_LENGTH, 2000, 5, Truncation.partialTanh(400, 0.75), false));
                previous = link;
            }
        }
        return world;
    }

    public static Result run(Integrator integrator, boolean collisions, int warmup, int measured) {
        World world = scene(integrator, collisions);
        for (int i = 0; i < warmup; i++) {
            world.update();
        }
        com.sun.management.ThreadMXBean threads = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        long thread = Thread.currentThread().getId();
        // The probes themselves may allocate (a JDK may wrap the id in an array, or initialise lazily on
        // first use): call each once, then measure the allocation probe empty and subtract it.
        threads.getCurrentThreadCpuTime();
        long probeStart = threads.getThreadAllocatedBytes(thread);
        long probeOverhead = threads.getThreadAllocatedBytes(thread) - probeStart + cpuProbeOverhead(threads, thread);
        long bytesBefore = threads.getThreadAllocatedBytes(thread);
        long cpuStart = threads.getCurrentThreadCpuTime();
        long start = System.nanoTime(); // determinism-exempt: benchmark timing, outside the simulation
        long hash = 0;
        for (int i = 0; i < measured; i++) {
            hash = world.update();
        }
        long elapsed = System.nanoTime() - start; // determinism-exempt: benchmark timing, outside the simulation
        long cpu = threads.getCurrentThreadCpuTime() - cpuStart;
        long bytes = threads.getThreadAllocatedBytes(thread) - bytesBefore - probeOverhead;
        int moving = world.bodies().size() - CHAINS;
        return new Result(integrator, collisions, moving, (double) bytes / measured, (double) elapsed / measured,
                (double) cpu / measured, hash);
    }

    /** Bytes one CPU-time probe allocates, measured around a lone call. */
    private static long cpuProbeOverhead(com.sun.management.ThreadMXBean threads, long thread) {
        long before = threads.getThreadAllocatedBytes(thread);
        threads.getCurrentThreadCpuTime();
        long after = threads.getThreadAllocatedBytes(thread);
        long empty = threads.getThreadAllocatedBytes(thread) - after;
        return Math.max(0, after - before - empty);
    }

    public static void main(String[] args) {
        int warmup = args.length > 0 ? Integer.parseInt(args[0]) : 1000;
        int measured = args.length > 1 ? Integer.parseInt(args[1]) : 500;
        PrintWriter out = new PrintWriter(System.out, true);
        report(out, warmup, measured);
    }

    /** Runs every integrator with collisions off and on and prints one table row each. */
    public static void report(PrintWriter out, int warmup, int measured) {
        out.printf(Locale.ROOT, "%-20s %-10s %6s %14s %14s %14s  %s%n", "integrator", "collisions", "bodies",
                "bytes/update", "ns/update", "cpu ns/update", "final hash");
        for (boolean collisions : new boolean[] {false, true}) {
            for (Integrator integrator : Integrator.values()) {
                Result r = run(integrator, collisions, warmup, measured);
                out.printf(Locale.ROOT, "%-20s %-10s %6d %14.1f %14.0f %14.0f  %s%n", r.integrator(),
                        r.collisions() ? "on" : "off", r.bodies(), r.bytesPerUpdate(), r.nanosPerUpdate(),
                        r.cpuNanosPerUpdate(), StateHash.hex(r.finalHash()));
            }
        }
        out.flush();
    }
}
