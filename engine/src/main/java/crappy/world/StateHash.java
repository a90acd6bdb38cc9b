package crappy.world;

import crappy.dynamics.Body;
import crappy.dynamics.Joint;
import java.util.List;

/**
 * The per-update state hash, a sum of per-body terms so that an update can keep it up to date by
 * re-hashing only the bodies it changed ({@link StateHasher}):
 * <pre>
 *   hash = finish(word(word(word(WORLD_SEED, update count), number of bodies), Σ term(body) mod 2⁶⁴))
 *   term(body) = finish(word(…word(word(BODY_SEED, id), x)…, ω) [, asleep, still time])
 * </pre>
 * where the values a term covers are the body's id, then the raw bits
 * ({@link Double#doubleToRawLongBits}) of origin x, origin y, angle, velocity x, velocity y and
 * angular velocity, then, only for a body that is asleep or has a still time other than +0.0
 * ({@link crappy.dynamics.SleepSettings}), 1 if asleep else 0 and the raw bits of its still time
 * (so a world that never sleeps hashes the same with sleeping on or off);
 * {@code word(h, v) = rotl(h XOR v·K1, 29)·K2} and {@code finish} is the SplitMix64 finaliser, all
 * mod 2⁶⁴. Raw bits, not values, so -0.0 and 0.0 and different NaNs count as different states.
 *
 * <p>Only when the world has joints, the joints' part follows: FNV-1a 64 ({@link #mix}) from that
 * hash over their number, then for every joint in id order its id and the raw bits of its
 * accumulated impulses ({@link Joint#impulses()}), which carry into the next update through the
 * warm start. A world without joints hashes exactly as if joints did not exist.
 *
 * <p>Why a sum: addition mod 2⁶⁴ does not depend on the order terms are added in, and a term can be
 * taken out again exactly, so a body that did not change costs nothing. The order of the bodies is
 * still covered, since each term includes its body's id. Every step is integer arithmetic, so the
 * hash is the same on every JVM. Each term mixes a body's words one 64-bit word at a time (rather
 * than byte by byte), which is also what makes re-hashing an awake body cheap.
 */
public final class StateHash {
    /**
     * Which definition of the hash this is, for anything that stores hashes (a trace's metadata
     * {@code hash_version}): 1 was FNV-1a 64 over every body's bytes in id order, 2 is the sum of
     * terms above. Raise it with any change to what a hash covers or how it is computed, so that
     * stored hashes of another definition are recognised as such rather than as divergences.
     */
    public static final int DEFINITION = 2;
    /** The FNV-1a 64 offset basis, for {@link #mix}. */
    public static final long OFFSET_BASIS = 0xcbf29ce484222325L;
    /** The FNV-1a 64 prime, for {@link #mix}. */
    public static final long PRIME = 0x100000001b3L;
    static final long WORLD_SEED = 0x243f6a8885a308d3L;
    static final long BODY_SEED = 0x13198a2e03707344L;
    private static final long K1 = 0x9e3779b97f4a7c15L;
    private static final long K2 = 0xc2b2ae3d27d4eb4fL;

    private StateHash() {
    }

    /** The state hash of {@code bodies} (in id order) after {@code updateCount} updates, computed from scratch. */
    public static long of(long updateCount, List<Body> bodies) {
        long sum = 0L;
        for (int i = 0, n = bodies.size(); i < n; i++) {
            sum += term(bodies.get(i));
        }
        return combine(updateCount, bodies.size(), sum);
    }

    /** The state hash of {@code bodies} and {@code joints} (both in id order) after {@code updateCount} updates. */
    public static long of(long updateCount, List<Body> bodies, List<Joint> joints) {
        return mixJoints(of(updateCount, bodies), joints);
    }

    /** Feeds the joints' part: nothing at all when there are none. */
    static long mixJoints(long hash, List<Joint> joints) {
        int n = joints.size();
        if (n == 0) {
            return hash;
        }
        long h = mix(hash, (long) n);
        for (int i = 0; i < n; i++) {
            Joint j = joints.get(i);
            h = mix(h, (long) j.id());
            for (double impulse : j.impulses()) {
                h = mix(h, impulse);
            }
        }
        return h;
    }

    /** The hash of a world of {@code bodyCount} bodies whose terms add up to {@code termSum}. */
    static long combine(long updateCount, int bodyCount, long termSum) {
        return finish(word(word(word(WORLD_SEED, updateCount), bodyCount), termSum));
    }

    /** One body's term: its id, pose, velocities and, when not the initial one, its sleep state. */
    static long term(Body b) {
        long h = word(BODY_SEED, b.id());
        h = word(h, Double.doubleToRawLongBits(b.positionX()));
        h = word(h, Double.doubleToRawLongBits(b.positionY()));
        h = word(h, Double.doubleToRawLongBits(b.angle()));
        h = word(h, Double.doubleToRawLongBits(b.velocityX()));
        h = word(h, Double.doubleToRawLongBits(b.velocityY()));
        h = word(h, Double.doubleToRawLongBits(b.angularVelocity()));
        long still = Double.doubleToRawLongBits(b.stillTime());
        if (b.isAsleep() || still != 0L) {
            h = word(word(h, b.isAsleep() ? 1L : 0L), still);
        }
        return finish(h);
    }

    /** Feeds one 64-bit word: a bijection of h for each v and of v for each h. */
    private static long word(long h, long v) {
        return Long.rotateLeft(h ^ (v * K1), 29) * K2;
    }

    /** The SplitMix64 finaliser: every input bit reaches every output bit. */
    private static long finish(long z) {
        z = (z ^ (z >>> 30)) * 0xbf58476d1ce4e5b9L;
        z = (z ^ (z >>> 27)) * 0x94d049bb133111ebL;
        return z ^ (z >>> 31);
    }

    /**
     * Feeds the 8 bytes of {@code value}, least significant first, into an FNV-1a 64 hash: a helper
     * for hashing other things byte by byte (the reference-engine scripts hash their poses with it).
     */
    public static long mix(long hash, long value) {
        long h = hash;
        for (int shift = 0; shift < 64; shift += 8) {
            h ^= (value >>> shift) & 0xffL;
            h *= PRIME;
        }
        return h;
    }

    /** Feeds the raw bits of {@code value} as {@link #mix(long, long)} does. */
    public static long mix(long hash, double value) {
        return mix(hash, Double.doubleToRawLongBits(value));
    }

    /** The hash as 16 lowercase hex digits, the form traces and reports print. */
    public static String hex(long hash) {
        return String.format("%016x", hash);
    }
}
