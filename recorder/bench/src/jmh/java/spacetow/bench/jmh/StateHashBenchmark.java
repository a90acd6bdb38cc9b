package spacetow.bench.jmh;

import crappy.dynamics.SleepSettings;
import crappy.world.Preset;
import crappy.world.StateHash;
import crappy.world.World;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import spacetow.bench.SceneBenchmark;

/**
 * The state hash ({@link StateHash#of}, what every update ends with) over the bodies of a bench
 * scene after its first update: {@code pyramid} (211 bodies) or {@code rain} (1003: 1000 circles and
 * the box's floor and walls).
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class StateHashBenchmark {
    @Param({"pyramid", "rain"})
    public String scene;

    private World world;

    @Setup
    public void build() {
        world = SceneBenchmark.scene(scene).build(SceneBenchmark.config(Preset.FAST, SleepSettings.OFF));
        world.update();
    }

    @Benchmark
    public long hash() {
        return StateHash.of(world.updateCount(), world.bodies());
    }
}
