package crappy.collision;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

class BroadPhaseTest {
    /** The packed pairs of {@code b}, in its order. */
    static long[] pairs(PairBuffer b) {
        long[] out = new long[b.size()];
        for (int i = 0; i < b.size(); i++) {
            out[i] = b.packed(i);
        }
        return out;
    }

    /**
     * A random scene: spread out (with some very tall boxes that span many rows), clustered, on an
     * integer grid so that many boxes touch exactly, all at one point, or scattered over a million
     * units so that the row count hits its cap.
     */
    static void randomScene(Random rnd, AabbSet moving, AabbSet statics) {
        moving.clear();
        statics.clear();
        int kind = rnd.nextInt(5);
        int nMoving = rnd.nextInt(150);
        int nStatic = rnd.nextInt(60);
        double extent = kind == 1 ? 3.0 : 50.0;
        int id = 0;
        // ids interleave moving and static bodies, as creation order would
        for (int k = 0; k < nMoving + nStatic; k++) {
            double x;
            double y;
            double w;
            double h;
            if (kind == 2) {
                x = rnd.nextInt(20);
                y = rnd.nextInt(20);
                w = rnd.nextInt(3);
                h = rnd.nextInt(3);
            } else if (kind == 3) {
                x = 1.5;
                y = -2.5;
                w = 0;
                h = 0;
            } else if (kind == 4) {
                x = rnd.nextDouble() * (rnd.nextBoolean() ? 1e6 : 10);
                y = rnd.nextDouble() * (rnd.nextBoolean() ? 1e6 : 10);
                w = rnd.nextDouble() * 3;
                h = rnd.nextDouble() * (rnd.nextInt(5) == 0 ? 1e5 : 3);
            } else {
                x = rnd.nextDouble() * extent;
                y = rnd.nextDouble() * extent;
                w = rnd.nextDouble() * (rnd.nextInt(10) == 0 ? 20.0 : 2.0);
                h = rnd.nextDouble() * (rnd.nextInt(20) == 0 ? 40.0 : 2.0);
            }
            boolean isStatic = k >= nMoving ? true : (k < nStatic && rnd.nextBoolean());
            (isStatic && statics.size() < nStatic ? statics : moving).add(id++, x, y, x + w, y + h);
        }
    }

    @Test
    void matchesBruteForceOnThousandSeededScenes() {
        Random rnd = new Random(20261213L);
        AabbSet moving = new AabbSet();
        AabbSet statics = new AabbSet();
        PairBuffer fast = new PairBuffer();
        PairBuffer slow = new PairBuffer();
        BroadPhase broad = new BroadPhase();
        long total = 0;
        for (int scene = 0; scene < 1000; scene++) {
            randomScene(rnd, moving, statics);
            StaticIndex index = StaticIndex.of(statics);
            broad.findPairs(moving, index, fast);
            BruteForceBroadPhase.findPairs(moving, statics, slow);
            int s = scene;
            assertArrayEquals(pairs(slow), pairs(fast), () -> "scene " + s);
            total += slow.size();
        }
        assertTrue(total > 10_000, "scenes should produce many overlaps, got " + total);
    }

    @Test
    void pairsComeOutInIdOrderAndStaticStaticIsSkipped() {
        AabbSet moving = new AabbSet();
        AabbSet statics = new AabbSet();
        moving.add(5, 0, 0, 1, 1);
        moving.add(2, 0.5, 0.5, 2, 2);
        statics.add(7, 0, 0, 3, 3);
        statics.add(1, 0, 0, 3, 3);
        PairBuffer out = new PairBuffer();
        new BroadPhase().findPairs(moving, StaticIndex.of(statics), out);
        assertEquals(5, out.size());
        int[][] expected = {{1, 2}, {1, 5}, {2, 5}, {2, 7}, {5, 7}};
        for (int i = 0; i < expected.length; i++) {
            assertEquals(expected[i][0], out.lowId(i));
            assertEquals(expected[i][1], out.highId(i));
        }
    }

    @Test
    void proxiesSpanningManyRowsAreStillPaired() {
        AabbSet moving = new AabbSet();
        for (int i = 0; i < 40; i++) {
            moving.add(i, 0, i, 0.5, i + 0.5); // small boxes stacked up the y axis
        }
        moving.add(40, 0.25, -1, 0.3, 100); // a pole through all of them
        moving.add(41, 0.2, -1, 0.35, 100); // and a second pole beside it
        PairBuffer fast = new PairBuffer();
        PairBuffer slow = new PairBuffer();
        new BroadPhase().findPairs(moving, StaticIndex.EMPTY, fast);
        BruteForceBroadPhase.findPairs(moving, new AabbSet(), slow);
        assertArrayEquals(pairs(slow), pairs(fast));
        assertEquals(40 + 40 + 1, fast.size());
    }

    @Test
    void repeatedCallsWithMovedProxiesStayExact() {
        Random rnd = new Random(7);
        AabbSet moving = new AabbSet();
        AabbSet statics = new AabbSet();
        randomScene(rnd, moving, statics);
        StaticIndex index = StaticIndex.of(statics);
        BroadPhase broad = new BroadPhase();
        PairBuffer fast = new PairBuffer();
        PairBuffer slow = new PairBuffer();
        AabbSet moved = new AabbSet();
        for (int frame = 0; frame < 50; frame++) {
            moved.clear();
            for (int i = 0; i < moving.size(); i++) {
                double dx = 0.3 * Math.sin(0.1 * frame + i);
                moved.add(moving.id(i), moving.minX(i) + dx, moving.minY(i), moving.maxX(i) + dx, moving.maxY(i));
            }
            broad.findPairs(moved, index, fast);
            BruteForceBroadPhase.findPairs(moved, statics, slow);
            assertArrayEquals(pairs(slow), pairs(fast));
        }
    }

    /** The order kept from the last call is only a starting point: unrelated boxes of the same count still pair exactly. */
    @Test
    void sameCountOfUnrelatedProxiesStaysExact() {
        Random rnd = new Random(11);
        BroadPhase broad = new BroadPhase();
        PairBuffer fast = new PairBuffer();
        PairBuffer slow = new PairBuffer();
        AabbSet moving = new AabbSet();
        for (int frame = 0; frame < 50; frame++) {
            moving.clear();
            for (int i = 0; i < 120; i++) {
                double x = 30 * rnd.nextDouble();
                double y = 30 * rnd.nextDouble();
                moving.add(rnd.nextInt(400), x, y, x + 2 * rnd.nextDouble(), y + 2 * rnd.nextDouble());
            }
            broad.findPairs(moving, StaticIndex.EMPTY, fast);
            BruteForceBroadPhase.findPairs(moving, new AabbSet(), slow);
            assertArrayEquals(pairs(slow), pairs(fast), "frame " + frame);
        }
    }
}
