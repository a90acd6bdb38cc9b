package crappy.collision;

import static crappy.collision.BroadPhaseTest.pairs;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;

import java.util.Random;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;

/**
 * {@link EnlargedPairs} keeps pairs across iterations; whatever it keeps, every iteration's pairs
 * must be exactly the brute-force pairs (and so {@link BroadPhase}'s), in the same order. Scenes are
 * sequences of iterations over moving, static and asleep boxes: boxes drifting by less than the
 * enlargement (the kept pairs serve), jumping far (they are found again), proxies leaving and
 * joining, asleep and static proxies changing, on a grid of quarters moved in sixteenths, so that
 * many boxes touch exactly (closed intervals: touching counts), or spread at random.
 */
class EnlargedPairsProperties {
    @Property(tries = 300)
    void everyIterationHasTheBruteForcePairsInIdOrder(@ForAll long seed, @ForAll @IntRange(max = 120) int movingCount,
            @ForAll @IntRange(max = 30) int staticCount, @ForAll @IntRange(max = 30) int sleeperCount,
            @ForAll @IntRange(max = 4) int motion, @ForAll boolean onGrid) {
        Random rnd = new Random(seed);
        // the drift per iteration: none, well inside the enlargement, about it, beyond it, far beyond
        double step = new double[] {0.0, 0.01, EnlargedPairs.ENLARGEMENT, 0.5, 5.0}[motion];
        Scene scene = new Scene(rnd, onGrid, movingCount, staticCount, sleeperCount);
        EnlargedPairs kept = new EnlargedPairs();
        PairBuffer actual = new PairBuffer();
        PairBuffer swept = new PairBuffer();
        PairBuffer expected = new PairBuffer();
        BroadPhase sweep = new BroadPhase();
        for (int iteration = 0; iteration < 40; iteration++) {
            scene.advance(rnd, iteration, step);
            kept.findPairs(scene.moving, scene.statics, scene.sleepers, actual);
            sweep.findPairs(scene.moving, scene.statics, scene.sleepers, swept);
            BruteForceBroadPhase.findPairs(scene.moving, scene.fixed(), expected);
            int at = iteration;
            assertArrayEquals(pairs(expected), pairs(swept), () -> "sweep, iteration " + at);
            assertArrayEquals(pairs(expected), pairs(actual), () -> "kept pairs, iteration " + at);
        }
    }

    /** Boxes with ids 0..n-1 shared out between moving, static and asleep, as body indexes are. */
    private static final class Scene {
        final AabbSet moving = new AabbSet();
        StaticIndex statics = StaticIndex.EMPTY;
        final StaticIndex sleepers = StaticIndex.empty();
        private final AabbSet staticBoxes = new AabbSet();
        private final AabbSet sleeperBoxes = new AabbSet();
        private final AabbSet all = new AabbSet();
        private final boolean onGrid;
        /** Whether each moving id is left out of the moving proxies this iteration. */
        private final boolean[] away;

        Scene(Random rnd, boolean onGrid, int movingCount, int staticCount, int sleeperCount) {
            this.onGrid = onGrid;
            int n = movingCount + staticCount + sleeperCount;
            away = new boolean[n];
            for (int id = 0; id < n; id++) {
                double x = coordinate(rnd);
                double y = coordinate(rnd);
                double w = onGrid ? rnd.nextInt(3) : rnd.nextDouble() * (rnd.nextInt(10) == 0 ? 12.0 : 1.5);
                double h = onGrid ? rnd.nextInt(3) : rnd.nextDouble() * (rnd.nextInt(10) == 0 ? 30.0 : 1.5);
                int kind = rnd.nextInt(Math.max(1, n));
                AabbSet into = kind < movingCount ? all : kind < movingCount + staticCount ? staticBoxes : sleeperBoxes;
                into.add(id, x, y, x + w, y + h);
            }
            statics = StaticIndex.of(staticBoxes);
            sleepers.rebuild(sleeperBoxes);
        }

        private double coordinate(Random rnd) {
            return onGrid ? rnd.nextInt(64) / 4.0 : rnd.nextDouble() * 20.0;
        }

        /** Moves every moving box by up to {@code step}; now and then changes which proxies there are. */
        void advance(Random rnd, int iteration, double step) {
            for (int i = 0; i < all.size(); i++) {
                double dx = onGrid ? gridStep(rnd, step) : step * (2 * rnd.nextDouble() - 1);
                double dy = onGrid ? gridStep(rnd, step) : step * (2 * rnd.nextDouble() - 1);
                all.set(i, all.minX(i) + dx, all.minY(i) + dy, all.maxX(i) + dx, all.maxY(i) + dy);
            }
            if (iteration % 11 == 5 && all.size() > 0) {
                int i = rnd.nextInt(all.size());
                away[all.id(i)] = !away[all.id(i)];
            }
            if (iteration % 13 == 8) {
                statics = StaticIndex.of(staticBoxes); // the same boxes in a new index
            }
            if (iteration % 17 == 12 && sleeperBoxes.size() > 0) {
                int i = rnd.nextInt(sleeperBoxes.size());
                sleeperBoxes.set(i, sleeperBoxes.minX(i) + 1.0, sleeperBoxes.minY(i), sleeperBoxes.maxX(i) + 1.0,
                        sleeperBoxes.maxY(i));
                sleepers.rebuild(sleeperBoxes); // in place: a sleeper moved (woke and fell asleep again)
            }
            moving.clear();
            for (int i = 0; i < all.size(); i++) {
                if (!away[all.id(i)]) {
                    moving.add(all.id(i), all.minX(i), all.minY(i), all.maxX(i), all.maxY(i));
                }
            }
        }

        /** -1, 0 or +1 times {@code step} rounded up to sixteenths: exact, so grid boxes touch exactly. */
        private static double gridStep(Random rnd, double step) {
            return (rnd.nextInt(3) - 1) * Math.ceil(step * 16.0) / 16.0;
        }

        /** The static and asleep boxes together: the brute force pairs moving boxes with both. */
        AabbSet fixed() {
            AabbSet f = new AabbSet();
            for (AabbSet s : new AabbSet[] {staticBoxes, sleeperBoxes}) {
                for (int i = 0; i < s.size(); i++) {
                    f.add(s.id(i), s.minX(i), s.minY(i), s.maxX(i), s.maxY(i));
                }
            }
            return f;
        }
    }
}
