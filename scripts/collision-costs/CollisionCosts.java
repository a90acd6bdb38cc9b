package collisioncosts;

import crappy.dynamics.Contacts;
import crappy.dynamics.Dynamics;
import crappy.dynamics.SleepSettings;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.lang.reflect.Field;
import java.util.Arrays;
import spacetow.bench.SceneBenchmark;

/**
 * What the broad and narrow phase cost on a bench scene's real state: the scene is run to update
 * {@code at} with {@code setting}, then the world is frozen there and its two collision stages are
 * called again and again on that state, in CPU time of this thread: {@link #BATCH} calls per
 * batch, {@link #BATCHES} batches, the least and the median batch printed per call.
 *
 * <p>The stages are the world's own (its private {@link Contacts} and {@link Dynamics}, reached by
 * reflection: this is a measuring tool, not a user of the engine). Called back to back they find
 * their data still in cache and the kept broad-phase pairs still valid, so the figures are what
 * the stages cost at the least; within an update the solver runs between them.
 */
public final class CollisionCosts {
    static final int BATCH = 200;
    static final int BATCHES = 60;

    public static void main(String[] args) throws ReflectiveOperationException {
        String scene = args[0];
        int at = Integer.parseInt(args[1]);
        WorldConfig config = SceneBenchmark.config(args[2], SleepSettings.OFF);
        World world = SceneBenchmark.scene(scene).build(config);
        for (int i = 0; i < at; i++) {
            world.update();
        }
        Contacts contacts = (Contacts) field(world, "contacts");
        Dynamics dynamics = (Dynamics) field(world, "dynamics");
        double h = config.iterationDeltaT();
        ThreadMXBean threads = ManagementFactory.getThreadMXBean();
        long[] pairs = new long[BATCHES];
        long[] collide = new long[BATCHES];
        for (int r = 0; r < BATCHES; r++) {
            long start = threads.getCurrentThreadCpuTime();
            for (int k = 0; k < BATCH; k++) {
                contacts.findPairs(dynamics, h);
            }
            long middle = threads.getCurrentThreadCpuTime();
            for (int k = 0; k < BATCH; k++) {
                contacts.collide();
            }
            pairs[r] = middle - start;
            collide[r] = threads.getCurrentThreadCpuTime() - middle;
        }
        System.out.printf("scene=%s update=%d setting=%s contact_points=%d findPairs_us=%s collide_us=%s%n", scene, at,
                args[2], contacts.points().size(), leastAndMedian(pairs), leastAndMedian(collide));
    }

    private static Object field(World world, String name) throws ReflectiveOperationException {
        Field f = World.class.getDeclaredField(name);
        f.setAccessible(true);
        return f.get(world);
    }

    /** {@code <least>/<median>} µs per call. */
    private static String leastAndMedian(long[] batches) {
        long[] sorted = batches.clone();
        Arrays.sort(sorted);
        return String.format("%.1f/%.1f", sorted[0] / 1e3 / BATCH, sorted[sorted.length / 2] / 1e3 / BATCH);
    }
}
