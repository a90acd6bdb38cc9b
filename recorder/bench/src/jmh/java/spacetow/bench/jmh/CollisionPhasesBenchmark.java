package spacetow.bench.jmh;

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

/**
 * The broad and narrow phases, through whole updates (the engine's collision code is internal): a
 * lattice of {@code side²} still diamonds ({@link DiamondLattice}).
 * <ul>
 * <li>{@code broad}: pitch 3, no two bounding boxes overlap, so an update is the broad phase plus
 * per-body integration, with no pair for the narrow phase;</li>
 * <li>{@code narrow}: pitch 1, every diamond's bounding box overlaps its four diagonal neighbours'
 * but no two diamonds touch: about {@code 2 · side²} polygon tests that find no contact, so the
 * solver has nothing to do. This score minus {@code broad}'s is the narrow phase.</li>
 * </ul>
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class CollisionPhasesBenchmark {
    @Param({"broad", "narrow"})
    public String phase;

    @Param({"32"})
    public int side;

    private World world;

    @Setup
    public void build() {
        double pitch = switch (phase) {
            case "broad" -> 3.0;
            case "narrow" -> 1.0;
            default -> throw new IllegalArgumentException("phase must be broad or narrow but was " + phase);
        };
        world = DiamondLattice.build(side, pitch);
    }

    @Benchmark
    public long update() {
        return world.update();
    }
}
