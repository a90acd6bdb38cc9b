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
 * lattice of {@code side²} still bodies ({@link Lattice}).
 * <ul>
 * <li>{@code broad}: diamonds at pitch 3, no two bounding boxes overlap, so an update is the broad
 * phase plus per-body integration, with no pair for the narrow phase;</li>
 * <li>{@code narrow}: diamonds at pitch 1, every diamond's bounding box overlaps its four diagonal
 * neighbours' but no two diamonds touch: about {@code 2 · side²} polygon tests that find no
 * contact, so the solver has nothing to do. This score minus {@code broad}'s is the narrow phase;</li>
 * <li>{@code circles}: circles at pitch 0.9, the same pattern of overlapping boxes without contact:
 * about {@code 2 · side²} circle–circle tests (rain's pairs), the broad phase over as many pairs
 * as {@code narrow}'s.</li>
 * </ul>
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class CollisionPhasesBenchmark {
    @Param({"broad", "narrow", "circles"})
    public String phase;

    @Param({"32"})
    public int side;

    private World world;

    @Setup
    public void build() {
        world = switch (phase) {
            case "broad" -> Lattice.diamonds(side, 3.0);
            case "narrow" -> Lattice.diamonds(side, 1.0);
            case "circles" -> Lattice.circles(side, 0.9);
            default -> throw new IllegalArgumentException("phase must be broad, narrow or circles but was " + phase);
        };
    }

    @Benchmark
    public long update() {
        return world.update();
    }
}
