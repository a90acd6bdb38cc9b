// The wall time of one settled update of a bench scene, robust to a loaded machine: the scene is
// settled for 120 updates, captured, and then restored and updated N times; prints the least, the
// 10th percentile and the median of the second half of those N updates (the first half warms the
// JIT; the least is the one a busy machine disturbs least) and the updates' state hash. Compare two builds by running them alternately, e.g.
//   java -cp A.jar scripts/SettledUpdate.java pyramid soft/1/4/1/3/relax 1 3000
//   java -cp B.jar scripts/SettledUpdate.java pyramid soft/1/4/1/3/relax 1 3000
// (SCENE SETTING VELOCITY_PASSES N; SETTING is "fast" or a study setting as `bench scene --setting`
// takes; the jar is recorder/cli/target/spacetow.jar). Not part of the build or the tests.
import crappy.dynamics.SleepSettings;
import crappy.world.Preset;
import crappy.world.World;
import crappy.world.WorldConfig;
import crappy.world.WorldState;
import java.util.Arrays;
import spacetow.bench.SceneBenchmark;

public class SettledUpdate {
    public static void main(String[] args) {
        String scene = args[0];
        String setting = args[1];
        int passes = Integer.parseInt(args[2]);
        int n = Integer.parseInt(args[3]);
        WorldConfig base = setting.equals("fast") ? SceneBenchmark.config(Preset.FAST, SleepSettings.OFF)
                : SceneBenchmark.config(setting, SleepSettings.OFF);
        World world = SceneBenchmark.scene(scene).build(base);
        for (int i = 0; i < 120; i++) {
            world.update(base);
        }
        WorldState settled = world.capture();
        WorldConfig config = base.withContacts(base.contacts().withVelocityPasses(passes));
        long[] nanos = new long[n];
        long hash = 0;
        for (int s = 0; s < n; s++) {
            world.restore(settled);
            long t0 = System.nanoTime();
            hash = world.update(config);
            nanos[s] = System.nanoTime() - t0;
        }
        Arrays.sort(nanos, n / 2, n);
        int half = n - n / 2;
        System.out.printf("scene=%s setting=%s velocity_passes=%d min_us=%.1f p10_us=%.1f median_us=%.1f hash=%016x%n",
                scene, setting, passes, nanos[n / 2] / 1000.0, nanos[n / 2 + half / 10] / 1000.0,
                nanos[n / 2 + half / 2] / 1000.0, hash);
    }
}
