package spacetow.game;

/**
 * A tiny seeded generator (SplitMix64, Steele, Lea and Flood 2014) for the debris: the algorithm is
 * a few exact integer operations, so the same seed gives the same numbers on every JVM, and the seed
 * can be recorded in a trace. Doubles are the top 53 bits scaled into [0, 1).
 */
final class SplitMix64 {
    private static final long GOLDEN_GAMMA = 0x9E3779B97F4A7C15L;

    private long state;

    SplitMix64(long seed) {
        this.state = seed;
    }

    long nextLong() {
        state += GOLDEN_GAMMA;
        return mix(state);
    }

    /** Uniform in [0, 1). */
    double nextDouble() {
        return (nextLong() >>> 11) * 0x1.0p-53;
    }

    /** Uniform in [lo, hi). */
    double between(double lo, double hi) {
        return lo + (hi - lo) * nextDouble();
    }

    /** The SplitMix64 output function; also a good way to derive one seed from several numbers. */
    static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }
}
