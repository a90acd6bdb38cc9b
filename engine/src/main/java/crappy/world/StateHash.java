package crappy.world;

import crappy.dynamics.Body;
import crappy.dynamics.Joint;
import java.util.List;

/**
 * The per-update state hash: FNV-1a 64 (offset basis 0xcbf29ce484222325, prime 0x100000001b3) over
 * bytes, each 64-bit value fed as its 8 bytes least significant first. The values, in order:
 * <ol>
 *   <li>the update count (number of completed updates),</li>
 *   <li>the number of bodies in the world,</li>
 *   <li>for every body in id order: its id, then the raw bits
 *       ({@link Double#doubleToRawLongBits}) of origin x, origin y, angle, velocity x, velocity y
 *       and angular velocity; then, only for a body that is asleep or has a still time other than
 *       +0.0 ({@link crappy.dynamics.SleepSettings}), 1 if asleep else 0, and the raw bits of its
 *       still time. A world that never sleeps therefore hashes exactly as before sleeping existed.</li>
 *   <li>only when the world has joints: their number, then for every joint in id order its id and
 *       the raw bits of its accumulated impulses ({@link Joint#impulses()}), which carry into the
 *       next update through the warm start. A world without joints hashes exactly as before joints
 *       existed.</li>
 * </ol>
 * Raw bits, not values, so -0.0 and 0.0 and different NaNs all count as different states.
 */
public final class StateHash {
    public static final long OFFSET_BASIS = 0xcbf29ce484222325L;
    public static final long PRIME = 0x100000001b3L;

    private StateHash() {
    }

    /** The state hash of {@code bodies} (in id order) after {@code updateCount} updates. */
    public static long of(long updateCount, List<Body> bodies) {
        long h = mix(OFFSET_BASIS, updateCount);
        int n = bodies.size();
        h = mix(h, (long) n);
        for (int i = 0; i < n; i++) {
            Body b = bodies.get(i);
            h = mix(h, (long) b.id());
            h = mix(h, b.positionX());
            h = mix(h, b.positionY());
            h = mix(h, b.angle());
            h = mix(h, b.velocityX());
            h = mix(h, b.velocityY());
            h = mix(h, b.angularVelocity());
            h = mixSleep(h, b);
        }
        return h;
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

    /** Feeds a body's sleep state when it is not the initial one (awake, still time +0.0). */
    static long mixSleep(long hash, Body b) {
        long still = Double.doubleToRawLongBits(b.stillTime());
        if (!b.isAsleep() && still == 0L) {
            return hash;
        }
        return mix(mix(hash, b.isAsleep() ? 1L : 0L), still);
    }

    /** Feeds the 8 bytes of {@code value}, least significant first. */
    public static long mix(long hash, long value) {
        long h = hash;
        for (int shift = 0; shift < 64; shift += 8) {
            h ^= (value >>> shift) & 0xffL;
            h *= PRIME;
        }
        return h;
    }

    /** Feeds the raw bits of {@code value}. */
    public static long mix(long hash, double value) {
        return mix(hash, Double.doubleToRawLongBits(value));
    }

    /** The hash as 16 lowercase hex digits, the form traces and reports print. */
    public static String hex(long hash) {
        return String.format("%016x", hash);
    }
}
