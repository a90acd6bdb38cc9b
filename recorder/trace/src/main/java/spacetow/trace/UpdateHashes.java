package spacetow.trace;

import java.util.Arrays;

/**
 * The state hash a replay reached after each update, kept by update when asked for (a replay of a
 * whole trace in memory), handed to a scratch file when one is given (upgrading a trace rewrites
 * its hashes: {@link SpilledHashes}), and not at all otherwise, so that a replay that only
 * compares takes no memory per update.
 */
final class UpdateHashes {
    private final boolean kept;
    private final SpilledHashes spilled;
    private long[] hashes = new long[0];

    UpdateHashes(boolean kept, SpilledHashes spilled) {
        this.kept = kept;
        this.spilled = spilled;
    }

    void put(long update, long hash) {
        if (spilled != null) {
            spilled.put(update, hash);
        }
        if (!kept) {
            return;
        }
        if (update >= hashes.length) {
            hashes = Arrays.copyOf(hashes, (int) Math.max(update + 1, Math.min(Integer.MAX_VALUE - 8, 2L * hashes.length)));
        }
        hashes[(int) update] = hash;
    }

    /** Index k: the hash after update k (0 where not simulated), for updates 0 to {@code updates}; empty when not kept. */
    long[] all(long updates) {
        return kept ? Arrays.copyOf(hashes, (int) updates + 1) : new long[0];
    }
}
