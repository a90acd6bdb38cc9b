package crappy.collision;

import java.util.Random;

/**
 * Broad-phase time per iteration against brute force at 100, 1 000 and 10 000 bodies (a tenth
 * static), in a square whose area grows with the count so density stays constant, bodies moving a
 * little each iteration. Run (see docs/collision.md):
 * {@code mvn -o -q -pl engine test-compile && java -cp engine/target/classes:engine/target/test-classes crappy.collision.BroadPhaseBenchmark}
 */
public final class BroadPhaseBenchmark {
    private BroadPhaseBenchmark() {
    }

    public static void main(String[] args) {
        System.out.println("| bodies | broad phase (CPU µs/iteration) | brute force (CPU µs/iteration) | pairs |");
        System.out.println("|---:|---:|---:|---:|");
        for (int n : new int[] {100, 1_000, 10_000}) {
            run(n);
        }
    }

    private static void run(int n) {
        Random rnd = new Random(n);
        double side = Math.sqrt(n) * 2.0;
        int nStatic = n / 10;
        AabbSet statics = new AabbSet();
        double[] x = new double[n - nStatic];
        double[] y = new double[n - nStatic];
        for (int i = 0; i < n; i++) {
            double px = rnd.nextDouble() * side;
            double py = rnd.nextDouble() * side;
            if (i < nStatic) {
                statics.add(i, px, py, px + 1.0, py + 0.2);
            } else {
                x[i - nStatic] = px;
                y[i - nStatic] = py;
            }
        }
        StaticIndex index = StaticIndex.of(statics);
        BroadPhase broad = new BroadPhase();
        AabbSet moving = new AabbSet();
        PairBuffer out = new PairBuffer();
        int frames = n >= 10_000 ? 200 : 2_000;
        int bruteFrames = n >= 10_000 ? 3 : (n >= 1_000 ? 100 : 2_000);
        long fast = time(frames, frame -> {
            fill(moving, x, y, nStatic, frame);
            broad.findPairs(moving, index, out);
        });
        long slow = time(bruteFrames, frame -> {
            fill(moving, x, y, nStatic, frame);
            BruteForceBroadPhase.findPairs(moving, statics, out);
        });
        fill(moving, x, y, nStatic, 0);
        BruteForceBroadPhase.findPairs(moving, statics, out);
        int bruteCount = out.size();
        broad.findPairs(moving, index, out);
        int pairs = out.size();
        if (bruteCount != pairs) {
            throw new IllegalStateException("broad phase and brute force disagree: " + pairs + " vs " + bruteCount);
        }
        System.out.printf("| %d | %.1f | %.1f | %d |%n", n, fast / 1e3 / frames, slow / 1e3 / bruteFrames, pairs);
    }

    private static void fill(AabbSet moving, double[] x, double[] y, int idOffset, int frame) {
        moving.clear();
        for (int i = 0; i < x.length; i++) {
            double dx = 0.001 * frame;
            moving.add(idOffset + i, x[i] + dx, y[i], x[i] + dx + 0.5, y[i] + 0.5);
        }
    }

    private interface Frame {
        void run(int frame);
    }

    /** Thread CPU time rather than wall time, so other load on the machine does not count. */
    private static final java.lang.management.ThreadMXBean CPU = java.lang.management.ManagementFactory.getThreadMXBean();

    /** CPU nanoseconds for {@code frames} frames, after as many warm-up frames. */
    private static long time(int frames, Frame f) {
        for (int i = 0; i < frames; i++) {
            f.run(i);
        }
        long t0 = CPU.getCurrentThreadCpuTime();
        for (int i = 0; i < frames; i++) {
            f.run(i);
        }
        return CPU.getCurrentThreadCpuTime() - t0;
    }
}
